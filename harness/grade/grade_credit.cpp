#include "harness/grade/grade_credit.h"

#include <algorithm>

namespace glc {
namespace {

// Under GL_NORMALIZE the GL normalizes each vertex's normal (spec 2.11.3), and the per-fragment
// reference renormalizes the interpolated normal as well. A Phong shader that normalizes only
// per fragment is equally right for the assignment: the reference with GL_NORMALIZE off, whose
// interpolated normal it still renormalizes, is that reading.
void normalize_per_fragment_only(Scene& scene) {
  for (Draw& d : scene.draws) d.state.enable.normalize = false;
}

// The (r . v)^s specular term courses teach, in place of GL's (n . h)^s (spec 2.14.1).
void reflection_specular(Scene& scene) {
  for (Draw& d : scene.draws) d.specular_model = SpecularModel::reflection;
}

}  // namespace

const std::vector<std::string>& credit_rule_names() {
  static const std::vector<std::string> names = {"all_or_nothing", "pixel_share", "tiers"};
  return names;
}

std::optional<CreditRule> parse_credit_rule(std::string_view name) {
  if (name == "all_or_nothing") return CreditRule::all_or_nothing;
  if (name == "pixel_share") return CreditRule::pixel_share;
  if (name == "tiers") return CreditRule::tiers;
  return std::nullopt;
}

double credit_share(const Credit& credit, bool passed, const CompareStats& stats) {
  if (passed) return 1;
  switch (credit.rule) {
    case CreditRule::all_or_nothing:
      return 0;
    case CreditRule::pixel_share:
      if (stats.compared <= 0) return 0;
      return std::clamp(
          1.0 - static_cast<double>(stats.failing) / static_cast<double>(stats.compared), 0.0, 1.0);
    case CreditRule::tiers:
      for (const CreditTier& t : credit.tiers)
        if (stats.max_difference <= t.max_lsb) return t.share;
      return 0;
  }
  return 0;
}

const std::vector<AcceptedVariant>& accepted_variants() {
  static const std::vector<AcceptedVariant> variants = {
      {"per_fragment_normalize",
       "under GL_NORMALIZE, the normal normalized per fragment only, not per vertex as well",
       normalize_per_fragment_only},
      {"reflection_specular", "the reflection vector's (R . V)^n instead of GL's (N . H)^n",
       reflection_specular},
  };
  return variants;
}

const AcceptedVariant* find_accepted_variant(std::string_view name) {
  for (const AcceptedVariant& v : accepted_variants())
    if (v.name == name) return &v;
  return nullptr;
}

}  // namespace glc
