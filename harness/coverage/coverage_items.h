// The rows of the coverage table (docs/coverage.md): every glLight parameter of every light,
// every glMaterial parameter per face, every glLightModel parameter, every colour-material face x
// mode, the enables, shade model, front face, cull face, specular model, the glBegin modes, the
// syntactic forms (projections, views, transform steps, meshes) and the boundary values of the
// lighting equation (boundaries.h). Everything but the boundaries is derived from the case
// format's key table (harness/case/case_keys.cpp), so a key added there becomes a row that no
// case reaches until count_coverage (coverage_counts.h) learns to count it.
#pragma once

#include <string>
#include <vector>

#include "harness/case/key_spec.h"

namespace glc {

struct CoverageItem {
  std::string id;     // stable: "light.3.spot_cutoff", "boundary.vertex_on_spot_axis"
  std::string group;  // the GL call or family: "glLight", "glMaterial", ..., "syntax", "boundary"
  std::string label;  // what a reader sees: "GL_LIGHT3 spot_cutoff"
  std::string spec;   // the OpenGL 2.1 section that specifies it: "2.14.1"
};

// The table's rows, derived from `spec` (the case format's key table) in table order, followed
// by the boundary values.
std::vector<CoverageItem> coverage_items_of(const Spec& spec);

// The value a key's one-line doc in the key table names as its default ("glShadeModel; default
// smooth" -> "smooth"), or "" when it names none.
std::string documented_default(const Spec& s);

// coverage_items_of(case_spec()), computed once.
const std::vector<CoverageItem>& coverage_items();

}  // namespace glc
