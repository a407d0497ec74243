// The state keys of docs/case-format.md (light_model, lights, material, enable, shade_model,
// front_face, cull_face, color_material) onto a FixedFunctionState, and specular_model, which is
// not GL state, onto a draw's SpecularModel. Both are used for the
// case level and again for each draw's overrides: a mapping merges key by key onto what it
// overrides; a list (lights, enable) replaces it.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>
#include <glm/glm.hpp>

#include "scene/state.h"

namespace glc {

// `view` is the modelview current when lights are specified (applied to `space: view` lights).
void apply_state_keys(const YAML::Node& node, const glm::dmat4& view, FixedFunctionState& state,
                      const std::string& file);

void apply_specular_model(const YAML::Node& node, SpecularModel& model);

}  // namespace glc
