// What the explorer compares on a scene, and what a disagreement is. The pairs are the suite's
// (docs/case-format.md "compare ... Not given"): every Mesa row of the catalog against the
// reference variant that models it, the reference modelling softpipe with softpipe's coverage,
// with the default tolerance; plus the built-in state probe (docs/builtin-state.md) where a GLSL
// backend is compared, since those programs read the built-ins.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "harness/case/load_case.h"
#include "harness/compare/compare.h"
#include "harness/isolation/render_case.h"
#include "scene/image.h"

namespace glc {

struct CheckPair {
  RenderVariant expected{};
  RenderVariant actual{};
  Tolerance tolerance{};
  bool builtin_state = false;  // the spec's built-in values against the GL's (no images)

  // "reference vs osmesa", "reference[softpipe] vs osmesa-softpipe", "spec vs builtin-state".
  std::string label() const;
  bool operator==(const CheckPair&) const = default;
};

// The pairs a scene is checked with: the default comparisons and every geometry submission
// variant (osmesa@arrays, ...) against the reference modelling its row, those whose actual
// backend is in `backends` (all when empty), and the built-in state probe when one of them is
// a GLSL backend.
std::vector<CheckPair> plan_check_pairs(const LoadedCase& loaded,
                                        const std::vector<std::string>& backends);

// The backends explore compares by default: the actual sides of plan_check_pairs.
std::vector<std::string> default_explore_backends();

struct Disagreement {
  CheckPair pair{};
  // What kind: "image" (the comparer failed the pair), "builtin-state" (an unexplained
  // built-in mismatch), or the failed render's kind ("crash", "timeout", "GL error", ...),
  // prefixed by the side ("actual crash").
  std::string kind{};
  std::string summary{};  // the comparer's statistics, the mismatch, or the failure message
  bool has_pixel = false;
  PixelPair worst{};  // the worst failing pixel (GL window coordinates)
  long failing = 0;   // failing pixels
  std::optional<Image> expected_image{};
  std::optional<Image> actual_image{};
  std::optional<CompareResult> comparison{};
};

}  // namespace glc
