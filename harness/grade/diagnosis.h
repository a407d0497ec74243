// Why a student's image fails an item: the reference is rendered once with each mistake of the
// catalogue (mistakes.h) that changes the image at all, and a mistake is named when its image
// explains the student's under the item's tolerance (docs/mistakes.md "Diagnosis").
#pragma once

#include <string>
#include <vector>

#include "harness/case/load_case.h"
#include "harness/compare/compare.h"
#include "scene/image.h"

namespace glc {

struct Diagnosis {
  std::vector<std::string> mistakes{};  // catalogue names whose image explains the student's,
                                        // best first
  std::string feedback{};  // one sentence per named mistake ("your image matches the reference
                           // with the reflection vector R.V instead of the half vector N.H.")
};

// The share of the correct reference's failing pixels a mistake's image must remove, when none
// matches, to be named as the closest.
inline constexpr double kClosestExplainedShare = 0.9;

// `loaded`: the item's case; `expected_backend`: the rubric's expected reference variant
// ("reference-phong" or "reference"); `student`: the student's image; `tolerance`: the item's.
// Renders the reference in this process (the staff's rubric cases, bounded by the loader's
// limits). Deterministic. No diagnosis when the student's image matches the correct reference,
// when the expected backend is not a reference, or when nothing explains the image.
Diagnosis diagnose(const LoadedCase& loaded, const std::string& expected_backend,
                   const Image& student, const Tolerance& tolerance);

}  // namespace glc
