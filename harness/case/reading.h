// Reading values the validator has already checked (validate.h), and reporting the semantic
// errors only the builders can see, at a node's location.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>
#include <glm/glm.hpp>

#include "scene/state.h"

namespace glc {

double number_of(const YAML::Node& node);
bool boolean_of(const YAML::Node& node);
glm::dvec3 vec3_of(const YAML::Node& node);
glm::dvec4 vec4_of(const YAML::Node& node);    // 3 numbers get w = 1, as glVertex3 does
glm::dmat4 matrix_of(const YAML::Node& node);  // 16 numbers, column-major

// node[key] read with `read` when present, else `fallback`.
template <typename T, typename Read>
T value_or(const YAML::Node& node, const char* key, T fallback, Read read) {
  const YAML::Node v = node[key];
  return v ? static_cast<T>(read(v)) : fallback;
}

[[noreturn]] void fail_at(const std::string& file, const YAML::Node& node,
                          const std::string& message);

}  // namespace glc
