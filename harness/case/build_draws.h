// One `draws[]` entry into Scene draws: a vertex list becomes one Draw; a mesh becomes one Draw
// per glBegin run it needs (a sphere as strips: one per stack).
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "harness/case/load_case.h"
#include "harness/case/work_limits.h"
#include "scene/scene.h"

namespace glc {

struct DrawContext {
  const std::string& file;
  glm::dmat4 view{1.0};  // the modelview before the draw's own transform
  glm::dmat4 projection{1.0};
  FixedFunctionState state;  // the case-level state the draw may override
  SpecularModel specular_model = SpecularModel::half_vector;  // likewise
  std::vector<CaseWarning>& warnings;
  WorkTally& work;  // every draw is counted before it is built
};

void append_draws(const YAML::Node& draw, const DrawContext& context, std::vector<Draw>& out);

}  // namespace glc
