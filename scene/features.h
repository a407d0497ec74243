// What a piece of fixed-function state actually uses, in the spirit of Mesa's ffvertex_prog.c
// state key: the reference evaluates only the terms these flags require, so a disabled feature
// costs nothing.
#pragma once

#include <cstdint>

#include "scene/state.h"

namespace glc {

struct Features {
  bool lighting = false;
  std::uint8_t enabled_lights = 0;     // bit i set: GL_LIGHTi enabled (and lighting on)
  std::uint8_t positional_lights = 0;  // enabled lights with w != 0
  std::uint8_t spot_lights = 0;        // enabled lights with spot_cutoff != 180 (any w)
  std::uint8_t attenuated_lights = 0;  // enabled positional lights with attenuation != (1,0,0)
  bool local_viewer = false;
  bool two_side = false;
  bool separate_specular = false;
  bool color_material = false;
  bool normalize = false;
  bool rescale_normal = false;
  bool reflection_specular = false;  // Draw::specular_model is SpecularModel::reflection
  bool flat = false;
  bool cull_face = false;
  bool depth_test = false;

  int light_count() const;
  Features& operator|=(const Features& other);
};

Features features_of(const FixedFunctionState& state);

}  // namespace glc
