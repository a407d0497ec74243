#include "harness/explore/deviation_models.h"

#include <algorithm>
#include <bit>

#include "harness/backends/catalog.h"

namespace glc {

const std::vector<DeviationModel>& deviation_models() {
  static const std::vector<DeviationModel> models = {
      {"vp-from-undivided-vertex",
       {"lights/vertex_w_positional"},
       {.vp_from_undivided_vertex = true}},
      {"strict-spot-cone", {"extremes/spot_cutoff_0_on_axis"}, {.strict_spot_cone = true}},
      {"zero-shininess-lit",
       {"extremes/shininess_0_spot", "extremes/shininess_0_attenuated",
        "extremes/shininess_0_outside_cone", "extremes/shininess_0_spot_two_draws"},
       {.zero_shininess_lit = true}},
  };
  return models;
}

ModelledDeviations deviations_for(const std::vector<const DeviationModel*>& models) {
  ModelledDeviations all;
  for (const DeviationModel* m : models) {
    all.vp_from_undivided_vertex |= m->deviations.vp_from_undivided_vertex;
    all.strict_spot_cone |= m->deviations.strict_spot_cone;
    all.zero_shininess_lit |= m->deviations.zero_shininess_lit;
  }
  return all;
}

std::vector<const DeviationModel*> explaining_models(Oracle& oracle, const LoadedCase& loaded,
                                                     const Disagreement& d,
                                                     unsigned long long* draws) {
  const CatalogRow* row = find_backend(d.pair.actual.backend);
  if (!row || row->kind != BackendKind::mesa_fixed_function || d.kind != "image" || !d.actual_image)
    return {};
  const std::optional<SubmitName> submit = parse_submit_name(d.pair.actual.backend);
  const bool immediate = !submit || submit->path == SubmitPath::immediate;
  unsigned long long mask = ~0ull;
  const auto agrees = [&](const std::vector<const DeviationModel*>& models) {
    ModelledDeviations flags = deviations_for(models);
    flags.zero_shininess_lit_draws = mask;
    const std::optional<Image> expected = oracle.render_expected_with(loaded, d.pair, flags);
    return expected && !compare_images(d.pair, *expected, *d.actual_image);
  };
  std::vector<const DeviationModel*> set;
  for (const DeviationModel& m : deviation_models()) set.push_back(&m);
  bool agreed = agrees(set);
  // Through glBegin/glEnd, which draws show zero-shininess-lit depends on Mesa's vertex
  // buffering: the other subsets of up to 5 draws, most draws first; of more, the first k.
  const std::size_t n = loaded.scene.draws.size();
  std::vector<unsigned long long> masks;
  const auto zero_shininess_matters = [&] {  // the model changes the picture at all
    ModelledDeviations on = deviations_for(set), off = on;
    off.zero_shininess_lit = false;
    const std::optional<Image> a = oracle.render_expected_with(loaded, d.pair, on);
    const std::optional<Image> b = oracle.render_expected_with(loaded, d.pair, off);
    return a && b && a->rgba8 != b->rgba8;
  };
  if (agreed || n < 2 || !immediate || !zero_shininess_matters()) {
  } else if (n <= 5) {
    for (unsigned long long m = 1; m + 1 < (1ull << n); ++m) masks.push_back(m);
    std::stable_sort(masks.begin(), masks.end(), [](unsigned long long a, unsigned long long b) {
      return std::popcount(a) > std::popcount(b);
    });
  } else {
    for (std::size_t k = n - 1; k >= 1 && k < 64; --k) masks.push_back((1ull << k) - 1);
  }
  for (std::size_t i = 0; !agreed && i < masks.size(); ++i) {
    mask = masks[i];
    agreed = agrees(set);
  }
  if (!agreed) return {};
  // Drop every model the agreement does not need, one at a time.
  for (std::size_t i = 0; i < set.size() && set.size() > 1;) {
    std::vector<const DeviationModel*> without = set;
    without.erase(without.begin() + static_cast<std::ptrdiff_t>(i));
    if (agrees(without))
      set = std::move(without);
    else
      ++i;
  }
  if (draws) *draws = mask;
  return set;
}

bool records_a_model(std::string_view case_name) {
  for (const DeviationModel& m : deviation_models())
    for (const std::string_view r : m.records)
      if (r == case_name) return true;
  return false;
}

std::string model_names(const std::vector<const DeviationModel*>& models) {
  std::string out;
  for (const DeviationModel* m : models) out += (out.empty() ? "" : " + ") + std::string(m->name);
  return out;
}

}  // namespace glc
