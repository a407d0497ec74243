#include "scene/features.h"

#include <bit>

#include "scene/scene.h"

namespace glc {

int Features::light_count() const {
  return std::popcount(enabled_lights);
}

Features& Features::operator|=(const Features& o) {
  lighting |= o.lighting;
  enabled_lights |= o.enabled_lights;
  positional_lights |= o.positional_lights;
  spot_lights |= o.spot_lights;
  attenuated_lights |= o.attenuated_lights;
  local_viewer |= o.local_viewer;
  two_side |= o.two_side;
  separate_specular |= o.separate_specular;
  color_material |= o.color_material;
  normalize |= o.normalize;
  rescale_normal |= o.rescale_normal;
  reflection_specular |= o.reflection_specular;
  flat |= o.flat;
  cull_face |= o.cull_face;
  depth_test |= o.depth_test;
  return *this;
}

Features features_of(const FixedFunctionState& s) {
  Features f;
  f.lighting = s.enable.lighting;
  f.flat = s.shade_model == ShadeModel::flat;
  f.cull_face = s.enable.cull_face;
  f.depth_test = s.enable.depth_test;
  if (!f.lighting) return f;
  for (int i = 0; i < kMaxLights; ++i) {
    const Light& l = s.lights[i];
    if (!l.enabled) continue;
    const auto bit = static_cast<std::uint8_t>(1u << i);
    f.enabled_lights |= bit;
    // Spec 2.14.1 defines spot_i from the cutoff alone (1 when c_rli = 180), whatever P_pli's
    // w, and for w = 0 gives P_pli V a value (the P1P2 rule for a point at infinity); att_i
    // alone is "1.0 otherwise" for w = 0. So a directional light can be a spotlight, with a
    // factor that is the same at every vertex. Mesa 22.3's ffvertex_prog.c agrees: it emits the
    // spot term for every light whose cutoff is not 180 (measured on llvmpipe and softpipe: a
    // directional light with its spot direction 45 degrees off gives 0 at cutoff 30, 128 at
    // cutoff 60 with exponent 2, as here).
    if (l.spot_cutoff != 180.0) f.spot_lights |= bit;
    if (!l.positional()) continue;
    f.positional_lights |= bit;
    if (l.constant_attenuation != 1.0 || l.linear_attenuation != 0.0 ||
        l.quadratic_attenuation != 0.0)
      f.attenuated_lights |= bit;
  }
  f.local_viewer = s.light_model.local_viewer;
  f.two_side = s.light_model.two_side;
  f.separate_specular = s.light_model.color_control == ColorControl::separate_specular_color;
  f.color_material = s.enable.color_material;
  f.normalize = s.enable.normalize;
  f.rescale_normal = s.enable.rescale_normal;
  return f;
}

Features Draw::features() const {
  Features f = features_of(state);
  f.reflection_specular = f.lighting && specular_model == SpecularModel::reflection;
  return f;
}

Features Scene::features() const {
  Features all;
  for (const Draw& d : draws) all |= d.features();
  return all;
}

}  // namespace glc
