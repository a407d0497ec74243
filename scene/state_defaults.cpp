// The one place the GL defaults that differ per light are set (spec table 6.10). Every other
// default is a member initializer in state.h; state_defaults_test.cpp checks them all.
#include "scene/state.h"

namespace glc {

std::array<Light, kMaxLights> FixedFunctionState::default_lights() {
  std::array<Light, kMaxLights> lights{};
  lights[0].diffuse = {1, 1, 1, 1};
  lights[0].specular = {1, 1, 1, 1};
  return lights;
}

}  // namespace glc
