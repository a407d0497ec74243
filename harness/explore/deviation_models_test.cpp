// Each modelled deviation is checked against the driver on the case that records it: the plain
// reference disagrees with Mesa there, the reference with the deviation agrees by the
// comparer's own rules, and explaining_models() names exactly that deviation.
#include "harness/explore/deviation_models.h"

#include <filesystem>

#include <catch2/catch.hpp>

#include "harness/backends/catalog.h"
#include "harness/explore/check_pair.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

LoadedCase record_case(std::string_view record) {
  const fs::path path = fs::path(GLC_SOURCE_DIR) / "cases" / (std::string(record) + ".yaml");
  return load_case(path.string(), (fs::path(GLC_SOURCE_DIR) / "cases").string(),
                   backend_vocabulary());
}

CheckPair pair_for(const std::string& actual) {
  CheckPair p;
  p.expected = modelling_variant(modelling_reference(actual).backend, actual);
  p.actual = modelling_variant(actual, p.expected.backend);
  return p;
}

// The drivers a model's record shows it on: the crack is softpipe's (llvmpipe snaps, and draws
// the pixel), the lighting deviations are every fixed-function driver's, the lagging material
// the GLSL programs'.
std::vector<std::string> backends_showing(const DeviationModel& model) {
  if (model.deviations.unsnapped_shared_edge_crack)
    return {"osmesa-softpipe", "osmesa-softpipe@arrays", "osmesa-softpipe@vbo"};
  if (model.deviations.per_vertex_back_material)  // a per-vertex material: glBegin/glEnd only
    return {"osmesa", "osmesa-softpipe", "egl"};
  if (model.deviations.previous_draw_material)  // the GLSL programs' material uniforms
    return {"glsl-gouraud", "glsl-phong", "glsl-phong-builtins"};
  return {"osmesa", "osmesa-softpipe", "egl@arrays"};
}

TEST_CASE("every modelled deviation reproduces the driver on its recorded case") {
  RenderingOracle oracle;
  for (const DeviationModel& model : deviation_models()) {
    for (const std::string_view record : model.records)
      for (const std::string& backend : backends_showing(model)) {
        const LoadedCase loaded = record_case(record);
        INFO(model.name << " on " << backend << ", " << record);
        const CheckPair pair = pair_for(backend);
        const std::optional<Disagreement> d = oracle.judge(loaded, {pair}).front();
        REQUIRE(d.has_value());  // the record is live: the spec's picture is not the driver's
        REQUIRE(d->kind == "image");
        unsigned long long draws = 0;
        const std::vector<const DeviationModel*> explained =
            explaining_models(oracle, loaded, *d, &draws);
        REQUIRE(explained.size() == 1);
        CHECK(explained.front()->name == model.name);
        // The two-draw records hold the material as uniforms at the first draw only, through
        // glBegin/glEnd only.
        const std::optional<SubmitName> submit = parse_submit_name(backend);
        const bool first_only = (record == "extremes/shininess_0_spot_two_draws" ||
                                 record == "two_side/back_material_second_draw" ||
                                 record == "builtins/material_second_draw") &&
                                (!submit || submit->path == SubmitPath::immediate);
        CHECK(draws == (first_only ? 1ull : ~0ull));
        ModelledDeviations flags = deviations_for({&model});
        flags.uniform_material_draws = draws;
        const std::optional<Image> modelled = oracle.render_expected_with(loaded, pair, flags);
        REQUIRE(modelled.has_value());
        CHECK_FALSE(compare_images(pair, *modelled, *d->actual_image).has_value());
      }
  }
}

TEST_CASE("a disagreement no model accounts for is not explained") {
  // A planted difference: the actual image is the reference's with one pixel changed.
  RenderingOracle oracle;
  const LoadedCase loaded = record_case("extremes/shininess_0_spot");
  CheckPair pair = pair_for("osmesa");
  Disagreement d;
  d.pair = pair;
  d.kind = "image";
  std::optional<Image> spec = oracle.render_expected_with(loaded, pair, {});
  REQUIRE(spec.has_value());
  Image changed = *spec;
  const std::size_t centre = (static_cast<std::size_t>(16) * changed.width + 16) * 4;
  changed.rgba8[centre] = 100;
  d.actual_image = changed;
  CHECK(explaining_models(oracle, loaded, d).empty());
  // Nor is a GLSL backend's disagreement: the models are of Mesa's fixed function.
  d.pair = pair_for("glsl-gouraud");
  CHECK(explaining_models(oracle, loaded, d).empty());
}

TEST_CASE("a model that excludes another is tried alone") {
  // The on-axis vertex of extremes/spot_cutoff_0_on_axis (shininess 0, cutoff 0), with a specular
  // material and normals tilted 45 degrees so that n . VP = 0.71 there: a driver whose float dot
  // product came out just above cos(0) = 1 lights it with the zero-shininess LIT (specular
  // 0.5 * 0.71^0.71 in place of 0.5), while strict-spot-cone darkens it. Planted: the reference
  // with zero-shininess-lit alone.
  RenderingOracle oracle;
  LoadedCase loaded = record_case("extremes/spot_cutoff_0_on_axis");
  for (Draw& draw : loaded.scene.draws) {
    draw.state.front_material.diffuse = {0, 0, 0, 1};
    draw.state.front_material.specular = {0.5, 0.5, 0.5, 1};
    for (Vertex& v : draw.vertices) v.normal = {1, 0, 1};
    draw.state.enable.normalize = true;
  }
  const CheckPair pair = pair_for("osmesa");
  ModelledDeviations zero;
  zero.zero_shininess_lit = true;
  const std::optional<Image> planted = oracle.render_expected_with(loaded, pair, zero);
  REQUIRE(planted.has_value());
  Disagreement d;
  d.pair = pair;
  d.kind = "image";
  d.actual_image = *planted;
  // The model changes the picture, and every model together does not reproduce it:
  // strict-spot-cone changes it too.
  const std::optional<Image> plain = oracle.render_expected_with(loaded, pair, {});
  REQUIRE(plain.has_value());
  REQUIRE(compare_images(pair, *plain, *planted).has_value());
  std::vector<const DeviationModel*> all;
  for (const DeviationModel& m : deviation_models()) all.push_back(&m);
  const std::optional<Image> every = oracle.render_expected_with(loaded, pair, deviations_for(all));
  REQUIRE(every.has_value());
  REQUIRE(compare_images(pair, *every, *planted).has_value());
  const std::vector<const DeviationModel*> explained = explaining_models(oracle, loaded, d);
  REQUIRE(explained.size() == 1);
  CHECK(explained.front()->name == "zero-shininess-lit");
}

}  // namespace
}  // namespace glc
