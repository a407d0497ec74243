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
      {"unsnapped-shared-edge-crack",
       {"rasterization/shared_edge_center"},
       {.unsnapped_shared_edge_crack = true}},
  };
  return models;
}

ModelledDeviations deviations_for(const std::vector<const DeviationModel*>& models) {
  ModelledDeviations all;
  for (const DeviationModel* m : models) {
    all.vp_from_undivided_vertex |= m->deviations.vp_from_undivided_vertex;
    all.strict_spot_cone |= m->deviations.strict_spot_cone;
    all.zero_shininess_lit |= m->deviations.zero_shininess_lit;
    all.unsnapped_shared_edge_crack |= m->deviations.unsnapped_shared_edge_crack;
  }
  return all;
}

namespace {

// The draw masks besides every draw, in the order they are tried: of up to 5 draws every other
// non-empty subset, most draws first; of more, the first k draws, k from n - 1 down to 1.
std::vector<unsigned long long> draw_subsets(std::size_t n) {
  std::vector<unsigned long long> masks;
  if (n <= 5) {
    for (unsigned long long m = 1; m + 1 < (1ull << n); ++m) masks.push_back(m);
    std::stable_sort(masks.begin(), masks.end(), [](unsigned long long a, unsigned long long b) {
      return std::popcount(a) > std::popcount(b);
    });
  } else {
    for (std::size_t k = std::min<std::size_t>(n - 1, 63); k >= 1; --k)
      masks.push_back((1ull << k) - 1);
  }
  return masks;
}

}  // namespace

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
  const ModelledDeviations all = deviations_for(set);
  const std::optional<Image> every_draw = oracle.render_expected_with(loaded, d.pair, all);
  bool agreed = every_draw && !compare_images(d.pair, *every_draw, *d.actual_image);
  // Through glBegin/glEnd, which draws show zero-shininess-lit depends on Mesa's vertex
  // buffering: where the model changes the picture at all, the other subsets of draws.
  if (!agreed && every_draw && immediate && loaded.scene.draws.size() >= 2) {
    ModelledDeviations off = all;
    off.zero_shininess_lit = false;
    const std::optional<Image> without = oracle.render_expected_with(loaded, d.pair, off);
    if (without && without->rgba8 != every_draw->rgba8)
      for (const unsigned long long m : draw_subsets(loaded.scene.draws.size())) {
        mask = m;
        if ((agreed = agrees(set))) break;
      }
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
