// Random scenes over the state space the case format covers (docs/explore.md "The generator"):
// every glLight parameter on all eight lights, glMaterial per face, the light model, colour
// material in every mode and face, the enables, shading, facing, the six primitive types and
// the four meshes, transforms with non-uniform, huge and tiny scales, and the four projections.
// Values mix uniform ranges with the spec's boundary values. A scene is a case tree
// (harness/case/case_writer.h), written as ordinary YAML and loaded by the real loader.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "harness/case/case_writer.h"

namespace glc {

struct GeneratedScene {
  CaseNode doc{};
  std::vector<std::string> coverage{};  // the coverage items (coverage_items()) it reaches
};

// The same seed gives the same scene on every platform (rng.h).
GeneratedScene generate_scene(std::uint64_t seed);

// Every state value the coverage line counts: each glLight pname on each light, each
// glMaterial pname per face, each glLightModel pname, each colour-material mode x face, the
// enables, shade models, faces, primitives, meshes, projections and the boundary values.
const std::vector<std::string>& coverage_items();

}  // namespace glc
