// How an item's points are earned (examples/grading/README.md "Partial credit"): the rubric's
// `credit` rule per item, and the named variants of the reference it accepts (`accept`). A
// variant is another correct reading of the assignment, never a looser threshold: the student's
// image is compared with the variant's image under the item's own tolerance.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "harness/compare/compare.h"
#include "scene/scene.h"

namespace glc {

enum class CreditRule {
  all_or_nothing,  // the points for a pass, else 0
  pixel_share,     // the points times the share of pixels within the tolerance
  tiers,           // the points times the share of the first tier whose max_lsb the image meets
};

struct CreditTier {
  int max_lsb = 0;   // the largest per-channel difference of the image
  double share = 0;  // of the item's points, in [0, 1]
};

struct Credit {
  CreditRule rule = CreditRule::all_or_nothing;
  std::vector<CreditTier> tiers{};  // for CreditRule::tiers, in ascending max_lsb
};

std::optional<CreditRule> parse_credit_rule(std::string_view name);
const std::vector<std::string>& credit_rule_names();

// The share of the item's points, in [0, 1]. A pass (every pixel within the tolerance, or
// excused on an edge) is always 1.
double credit_share(const Credit& credit, bool passed, const CompareStats& stats);

// One correct reading of an assignment that the reference does not take by default.
struct AcceptedVariant {
  std::string_view name{};
  std::string_view meaning{};  // for the rubric's documentation and the student's feedback
  void (*change_scene)(Scene&) = nullptr;
};

// per_fragment_normalize, reflection_specular.
const std::vector<AcceptedVariant>& accepted_variants();
const AcceptedVariant* find_accepted_variant(std::string_view name);

}  // namespace glc
