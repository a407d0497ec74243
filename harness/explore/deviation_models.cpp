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
      {"per-vertex-back-material",
       {"two_side/back_material_second_draw"},
       {.per_vertex_back_material = true}},
      {"previous-draw-material",
       {"builtins/material_second_draw"},
       {.previous_draw_material = true}},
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
    all.per_vertex_back_material |= m->deviations.per_vertex_back_material;
    all.previous_draw_material |= m->deviations.previous_draw_material;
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

// Every non-empty set of `models`, in their order within a set: all of them first, then the
// larger sets before the smaller.
std::vector<std::vector<const DeviationModel*>> model_sets(
    const std::vector<const DeviationModel*>& models) {
  std::vector<unsigned> masks;
  for (unsigned m = (1u << models.size()) - 1; m >= 1; --m) masks.push_back(m);
  std::stable_sort(masks.begin(), masks.end(),
                   [](unsigned a, unsigned b) { return std::popcount(a) > std::popcount(b); });
  std::vector<std::vector<const DeviationModel*>> sets;
  for (const unsigned m : masks) {
    std::vector<const DeviationModel*> set;
    for (std::size_t i = 0; i < models.size(); ++i)
      if ((m >> i) & 1) set.push_back(models[i]);
    sets.push_back(std::move(set));
  }
  return sets;
}

// Whether a model can change the pair's reference at all: previous-draw-material is a GLSL
// program's, the others the fixed function's; the crack only without snapping;
// per-vertex-back-material and previous-draw-material only on draws outside
// uniform_material_draws (`every_draw_uniform`).
bool can_change(const DeviationModel& m, const CheckPair& pair, BackendKind kind,
                bool every_draw_uniform) {
  if ((kind == BackendKind::glsl) != m.deviations.previous_draw_material) return false;
  if (m.deviations.unsnapped_shared_edge_crack)
    return pair.expected.coverage_profile().subpixel_bits == 0;
  if (m.deviations.per_vertex_back_material || m.deviations.previous_draw_material)
    return !every_draw_uniform;
  return true;
}

}  // namespace

std::vector<const DeviationModel*> explaining_models(Oracle& oracle, const LoadedCase& loaded,
                                                     const Disagreement& d,
                                                     unsigned long long* draws) {
  const CatalogRow* row = find_backend(d.pair.actual.backend);
  if (!row || row->kind == BackendKind::reference || d.kind != "image" || !d.actual_image)
    return {};
  const std::optional<SubmitName> submit = parse_submit_name(d.pair.actual.backend);
  const bool immediate = !submit || submit->path == SubmitPath::immediate;
  unsigned long long mask = ~0ull;
  const auto agrees = [&](const std::vector<const DeviationModel*>& models) {
    ModelledDeviations flags = deviations_for(models);
    flags.uniform_material_draws = mask;
    const std::optional<Image> expected = oracle.render_expected_with(loaded, d.pair, flags);
    return expected && !compare_images(d.pair, *expected, *d.actual_image);
  };
  std::vector<const DeviationModel*> uniform_models, all_models;
  for (const DeviationModel& m : deviation_models()) {
    if (can_change(m, d.pair, row->kind, true)) uniform_models.push_back(&m);
    if (can_change(m, d.pair, row->kind, false)) all_models.push_back(&m);
  }
  if (all_models.empty()) return {};
  const std::vector<std::vector<const DeviationModel*>> sets = model_sets(uniform_models);
  const std::optional<Image> every_draw =
      oracle.render_expected_with(loaded, d.pair, deviations_for(uniform_models));
  std::vector<const DeviationModel*> set;
  bool agreed = every_draw && !compare_images(d.pair, *every_draw, *d.actual_image);
  if (agreed) set = uniform_models;
  // Models can exclude each other where the reference's tie and Mesa's float fall on opposite
  // sides (strict-spot-cone darkens a vertex that Mesa's rounding put inside the cone, where
  // zero-shininess-lit alone accounts for the picture): every smaller set, on every draw.
  for (std::size_t i = 1; !agreed && every_draw && i < sets.size(); ++i)
    if ((agreed = agrees(sets[i]))) set = sets[i];
  // Through glBegin/glEnd, which draws Mesa takes the material of per vertex depends on its
  // vertex buffering (modelled_deviations.h, uniform_material_draws): where that changes the
  // picture at all, the other subsets of draws, with every model, with zero-shininess-lit alone
  // and with per-vertex-back-material alone.
  if (!agreed && every_draw && immediate && loaded.scene.draws.size() >= 2) {
    ModelledDeviations per_vertex = deviations_for(all_models);
    per_vertex.uniform_material_draws = 0;
    const std::optional<Image> none_uniform =
        oracle.render_expected_with(loaded, d.pair, per_vertex);
    std::vector<std::vector<const DeviationModel*>> tries = {all_models};
    for (const DeviationModel* m : all_models)
      if (m->deviations.zero_shininess_lit || m->deviations.per_vertex_back_material)
        tries.push_back({m});
    if (none_uniform && none_uniform->rgba8 != every_draw->rgba8)
      for (const unsigned long long m : draw_subsets(loaded.scene.draws.size())) {
        mask = m;
        for (const std::vector<const DeviationModel*>& t : tries)
          if ((agreed = agrees(t))) {
            set = t;
            break;
          }
        if (agreed) break;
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
