// What a Scene (and a case file's syntax) exercises, as counts per coverage row
// (coverage_items.h). This is the accounting `glconform coverage` tabulates over the suite, and
// that a scene generator can run on each scene it makes and merge:
//
//   CoverageCounts total;
//   for (const Scene& s : generated) merge(total, count_coverage(s));
//   for (const CoverageItem& item : coverage_items()) if (!total.reached(item.id)) ...
//
// What counts (docs/coverage.md "What counts"): a GL parameter set to a value other than its GL
// default where it takes effect (an enabled light of a lit draw; the back material only under
// two-sided lighting; a material parameter not replaced by colour material; spot direction and
// exponent only on a spot light; attenuation only on a positional light), a mode or enable in
// use, a boundary reached (boundaries.h). A default value never counts.
#pragma once

#include <map>
#include <string>

#include <yaml-cpp/yaml.h>

#include "harness/case/load_case.h"
#include "scene/scene.h"

namespace glc {

struct CoverageCounts {
  std::map<std::string, int> hits;  // row id -> draws (or syntactic uses) that reach it

  bool reached(const std::string& id) const;
};

// The state rows and boundaries a Scene reaches: one hit per draw that reaches a row.
CoverageCounts count_coverage(const Scene& scene);

// The syntactic rows (projection, view and transform forms, meshes and their primitives) a
// case's YAML tree uses, one hit per use. The tree is a valid case (the loader accepted it).
CoverageCounts count_syntax(const YAML::Node& case_root);

// count_coverage of its Scene merged with count_syntax of its file, read again.
CoverageCounts count_case(const LoadedCase& loaded);

// Adds `other`'s hits to `into`.
void merge(CoverageCounts& into, const CoverageCounts& other);

}  // namespace glc
