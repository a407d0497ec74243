// Delta debugging of a case tree (docs/explore.md "The minimizer"), in the manner of Zeller's
// ddmin and C-Reduce's passes: shrink the image; drop draws, lights, vertices, enables and
// transform steps (halves first, then smaller chunks); remove state keys one at a time, which
// resets each to its GL default, since the loader fills in every default; round numbers. An
// edit is kept when `still_fails` says the edited case still shows the same disagreement; the
// passes repeat until a whole round keeps nothing or the budget is spent.
#pragma once

#include <functional>

#include "harness/case/case_writer.h"

namespace glc {

struct MinimizeLimits {
  int max_tests = 400;      // calls of still_fails
  double max_seconds = 90;  // wall time
  int min_size = 4;         // the image is not shrunk below this many pixels a side
};

struct MinimizeResult {
  CaseNode doc{};
  int tests = 0;     // calls of still_fails
  int accepted = 0;  // edits kept
  bool budget_spent = false;
};

MinimizeResult minimize_case(CaseNode doc, const std::function<bool(const CaseNode&)>& still_fails,
                             const MinimizeLimits& limits = {});

}  // namespace glc
