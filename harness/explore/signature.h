// Triage (docs/explore.md "Triage"): a minimized case's signature is its backend pair, the kind
// of disagreement and the state keys left in it, which the minimizer could not remove without
// losing the disagreement. A hundred hits of one bug share one signature.
#pragma once

#include <set>
#include <string>

#include "harness/case/case_writer.h"

namespace glc {

struct Signature {
  std::string pair{};  // CheckPair::label()
  std::string kind{};  // Disagreement::kind
  // State keys as paths without indices, top level and draw overrides alike:
  // "lights.spot_cutoff", "material.back.diffuse"; enumerations and booleans with their value
  // ("shade_model=flat", "enable=color_material", "light_model.two_side=true"), and the
  // boundary values of spot_cutoff, spot_exponent and shininess with theirs
  // ("lights.spot_cutoff=0"). Of the geometry: "primitive=quads" (a primitive other than the
  // default left in), "vertices.w!=1", "vertices.color" (vertex colours that differ).
  std::set<std::string> keys{};

  std::string text() const;  // "reference vs osmesa, image: enable=lighting, lights.position"
  auto operator<=>(const Signature&) const = default;
};

// One bug as seen through the submit paths of a backend: a signature with the paths, and the
// quad split of the reference modelling them, dropped from its pair ("reference[quads v1-v3] vs
// osmesa@vbo" -> "reference vs osmesa"), so the same disagreement on
// osmesa, osmesa@arrays, osmesa@vbo and osmesa@display_list is one family in the report.
Signature family_of(const Signature& signature);

// The state keys and geometry of a case tree (Signature::keys).
std::set<std::string> state_keys(const CaseNode& doc);

}  // namespace glc
