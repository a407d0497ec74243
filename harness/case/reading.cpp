#include "harness/case/reading.h"

#include "harness/case/load_case.h"
#include "harness/case/scalars.h"
#include "harness/case/validate.h"

namespace glc {

double number_of(const YAML::Node& node) {
  return resolve_scalar(node).number;
}
bool boolean_of(const YAML::Node& node) {
  return resolve_scalar(node).boolean;
}

glm::dvec3 vec3_of(const YAML::Node& node) {
  return {number_of(node[0]), number_of(node[1]), number_of(node[2])};
}

glm::dvec4 vec4_of(const YAML::Node& node) {
  const double w = node.size() == 4 ? number_of(node[3]) : 1.0;
  return {number_of(node[0]), number_of(node[1]), number_of(node[2]), w};
}

glm::dmat4 matrix_of(const YAML::Node& node) {
  glm::dmat4 m{1.0};
  for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = number_of(node[i]);
  return m;
}

void fail_at(const std::string& file, const YAML::Node& node, const std::string& message) {
  const Location l = location_of(node);
  throw CaseError(file, l.line, l.column, message);
}

}  // namespace glc
