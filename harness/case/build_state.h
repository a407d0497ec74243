// The state keys of docs/case-format.md (light_model, lights, material, enable, shade_model,
// front_face, cull_face, color_material, specular_model) onto a FixedFunctionState. Used for the
// case level and again for each draw's overrides: a mapping merges key by key onto what it
// overrides; a list (lights, enable) replaces it.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>
#include <glm/glm.hpp>

#include "reference_impl/state.h"

namespace glc {

// `view` is the modelview current when lights are specified (applied to `space: view` lights).
void apply_state_keys(const YAML::Node& node, const glm::dmat4& view, FixedFunctionState& state,
                      const std::string& file);

}  // namespace glc
