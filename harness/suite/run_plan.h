// What `glconform run` will do, decided before anything renders: which case files, which
// comparisons per case (the case's own or the defaults), which renders they need, and which
// shard of the suite this process runs. Bad input surfaces here, so nothing is half-run.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "harness/case/case_files.h"
#include "harness/case/load_case.h"
#include "harness/compare/compare.h"
#include "harness/isolation/render_case.h"

namespace glc {

struct PlannedComparison {
  RenderVariant expected;
  RenderVariant actual;
  Tolerance tolerance;
  std::optional<KnownDeviation> deviation;  // the case's record for `actual`, if any
  std::string not_supported;                // set: reported as not supported without rendering
};

struct PlannedCase {
  LoadedCase loaded;
  std::vector<PlannedComparison> comparisons;
  // Whether the built-in state probe runs (docs/builtin-state.md): for a case compared on a GL
  // backend, in a run of every backend or of a selection that holds a GLSL backend (capability
  // glsl-120), whose programs read the built-ins.
  bool builtin_state = false;

  // Each variant the comparisons need, once: a render is reused by every comparison using it.
  std::vector<RenderVariant> renders() const;
};

struct RunSelection {
  std::vector<std::string> paths{"cases"};  // files or folders (searched for *.yaml)
  std::string cases_root = "cases";         // names are paths under it without .yaml
  std::vector<std::string> backends;  // empty: all; else keep comparisons whose actual is listed
  std::string filter;                 // ECMAScript regex searched in the case name
  int shard_index = 1;                // 1-based, as CI matrices count
  int shard_count = 1;
};

// The comparisons a loaded case asks for, or the defaults (see run_plan.cpp), restricted to
// `backends` when it is not empty.
std::vector<PlannedComparison> plan_comparisons(const LoadedCase& loaded,
                                                const std::vector<std::string>& backends);

// Loads every case (CaseError on the first bad one), then filters and shards. Throws
// std::invalid_argument for a bad selection (unknown backend, bad regex, missing path).
std::vector<PlannedCase> plan_run(const RunSelection& selection);

}  // namespace glc
