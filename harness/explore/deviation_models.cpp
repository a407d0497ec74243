#include "harness/explore/deviation_models.h"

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

ModelledDeviations deviations_for(const std::vector<const DeviationModel*>& models,
                                  const std::string& actual_backend) {
  const std::optional<SubmitName> submit = parse_submit_name(actual_backend);
  ModelledDeviations all;
  all.zero_shininess_lit_first_draw_only = !submit || submit->path == SubmitPath::immediate;
  for (const DeviationModel* m : models) {
    all.vp_from_undivided_vertex |= m->deviations.vp_from_undivided_vertex;
    all.strict_spot_cone |= m->deviations.strict_spot_cone;
    all.zero_shininess_lit |= m->deviations.zero_shininess_lit;
  }
  return all;
}

std::vector<const DeviationModel*> explaining_models(Oracle& oracle, const LoadedCase& loaded,
                                                     const Disagreement& d) {
  const CatalogRow* row = find_backend(d.pair.actual.backend);
  if (!row || row->kind != BackendKind::mesa_fixed_function || d.kind != "image" || !d.actual_image)
    return {};
  const auto agrees = [&](const std::vector<const DeviationModel*>& models) {
    const std::optional<Image> expected =
        oracle.render_expected_with(loaded, d.pair, deviations_for(models, d.pair.actual.backend));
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
