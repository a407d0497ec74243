#include "harness/explore/deviation_models.h"

#include "harness/backends/catalog.h"

namespace glc {
namespace {

ModelledDeviations combined(const std::vector<const DeviationModel*>& models) {
  ModelledDeviations all;
  for (const DeviationModel* m : models) {
    all.vp_from_undivided_vertex |= m->deviations.vp_from_undivided_vertex;
    all.strict_spot_cone |= m->deviations.strict_spot_cone;
    all.zero_shininess_lit |= m->deviations.zero_shininess_lit;
  }
  return all;
}

}  // namespace

const std::vector<DeviationModel>& deviation_models() {
  static const std::vector<DeviationModel> models = {
      {"vp-from-undivided-vertex",
       "lights/vertex_w_positional",
       {.vp_from_undivided_vertex = true}},
      {"strict-spot-cone", "extremes/spot_cutoff_0_on_axis", {.strict_spot_cone = true}},
      {"zero-shininess-lit", "extremes/shininess_0_spot", {.zero_shininess_lit = true}},
  };
  return models;
}

std::vector<const DeviationModel*> explaining_models(Oracle& oracle, const LoadedCase& loaded,
                                                     const Disagreement& d) {
  const CatalogRow* row = find_backend(d.pair.actual.backend);
  if (!row || row->kind != BackendKind::mesa_fixed_function || d.kind != "image" || !d.actual_image)
    return {};
  const auto agrees = [&](const std::vector<const DeviationModel*>& models) {
    const std::optional<Image> expected =
        oracle.render_expected_with(loaded, d.pair, combined(models));
    return expected && !compare_images(d.pair, *expected, *d.actual_image);
  };
  std::vector<const DeviationModel*> set;
  for (const DeviationModel& m : deviation_models()) set.push_back(&m);
  if (!agrees(set)) return {};
  // Drop every model the agreement does not need, one at a time.
  for (std::size_t i = 0; i < set.size() && set.size() > 1;) {
    std::vector<const DeviationModel*> without = set;
    without.erase(without.begin() + static_cast<std::ptrdiff_t>(i));
    if (agrees(without))
      set = std::move(without);
    else
      ++i;
  }
  return set;
}

std::string model_names(const std::vector<const DeviationModel*>& models) {
  std::string out;
  for (const DeviationModel* m : models) out += (out.empty() ? "" : " + ") + std::string(m->name);
  return out;
}

}  // namespace glc
