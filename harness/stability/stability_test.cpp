// The stability report's invariants on every case of cases/extremes, and what it must find at
// the extremes whose float behaviour follows from the arithmetic (each derived in the case's
// header comment).
#include <string>

#include <catch2/catch.hpp>

#include "harness/backends/catalog.h"
#include "harness/case/case_files.h"
#include "harness/case/load_case.h"
#include "harness/stability/stability_case.h"
#include "harness/stability/stability_report.h"

namespace glc {
namespace {

const std::string kRoot = std::string(GLC_SOURCE_DIR) + "/cases";

StabilityCase measured(const std::string& name) {
  return stability_case(load_case(kRoot + "/" + name + ".yaml", kRoot, backend_vocabulary()), {});
}

TEST_CASE("every extremes case holds the stability report's invariants") {
  std::vector<StabilityCase> cases;
  for (const std::string& f : discover_case_files({kRoot + "/extremes"})) {
    cases.push_back(stability_case(load_case(f, kRoot, backend_vocabulary()), {}));
    const std::vector<std::string> v = stability_violations(cases.back());
    INFO(cases.back().name << ": " << (v.empty() ? "" : v.front()));
    CHECK(v.empty());
    CHECK(cases.back().output_finite);
  }
  CHECK(cases.size() >= 31);
  CHECK(stability_report(cases).find("## Where float breaks down") != std::string::npos);
}

TEST_CASE("float breaks down at coordinates of 1e7, and the vertex stage is to blame") {
  // The ulp of float at 1e7 is 1: a unit sphere's eye-space x snaps to whole numbers.
  const StabilityCase c = measured("extremes/coordinates_1e7");
  INFO(stability_report({c}));
  CHECK(c.fixed_function.stats.max_difference > 50);
  CHECK(c.fixed_function.coverage_only > 0);  // the silhouette moves with the snapped vertices
  REQUIRE_FALSE(c.fixed_function.blame.empty());
  CHECK(c.fixed_function.blame.front().term == "vertex stage (eye position, normal)");
  CHECK(c.fixed_function.blame.front().lsb > 1);
}

TEST_CASE("under NORMALIZE float loses a denormal normal that double recovers") {
  // 1e-39 is a float denormal: n . n = 1e-78 underflows to 0 in float, so float takes the zero
  // normal (undefined, ambient 0.04 -> 10) where double normalizes to (0, 0, 1): 0.84 -> 214.
  const StabilityCase c = measured("extremes/denormal_normal_normalize");
  INFO(stability_report({c}));
  CHECK(c.fixed_function.float_only_undefined > 0);
  CHECK(c.fixed_function.float_only_undefined_max == 214 - 10);
}

TEST_CASE("a cutoff-0 spot one ulp outside is left undefined, since one rounding decides it") {
  const StabilityCase c = measured("extremes/spot_cutoff_0_ulp_outside");
  INFO(stability_report({c}));
  // P_pli V . s is 1 - 2^-52 in double and 1 in float at the centre vertex: within 1e-5 of
  // cos 0, where spec 2.1.1's accuracy lets a GL take either side (lighting.h
  // spot_edge_uncertain), so both precisions mark what that vertex colours undefined and
  // nothing outside the masks differs.
  CHECK(c.undefined_pixels > 0);
  CHECK(c.fixed_function.stats.max_difference <= 1);
}

TEST_CASE("float and double agree where the extremes are exact in both") {
  // Colours of 1e6 saturate in both precisions; a cutoff of 180 is no spot test at all.
  for (const char* name : {"extremes/colors_1e6", "extremes/spot_cutoff_180_behind"}) {
    const StabilityCase c = measured(name);
    INFO(name << "\n" << stability_report({c}));
    CHECK(c.fixed_function.stats.max_difference <= 1);
    CHECK(c.nonfinite.empty());
  }
}

TEST_CASE("a zero normal under NORMALIZE is marked undefined, as the spec leaves it") {
  const StabilityCase c = measured("extremes/zero_normal_normalize");
  CHECK(c.undefined_pixels > 0);
  CHECK(c.output_finite);
}

TEST_CASE("a vertex whose lighting is exact in float has no term to blame") {
  // n = VP = h = (0, 0, 1): every factor is 0 or 1 in both precisions.
  Draw d;
  d.state.enable.lighting = true;
  d.state.lights[0].enabled = true;
  d.state.front_material.specular = {1, 1, 1, 1};
  d.state.front_material.shininess = 10;
  Vertex v;
  v.position = {0.25, 0.5, 0, 1};
  const std::vector<TermBlame> blame =
      blame_terms(make_draw_setup<double>(d), make_draw_setup<float>(d), v);
  REQUIRE(blame.size() == 5);  // the vertex stage and four factors of light 0
  for (const TermBlame& b : blame) {
    INFO(b.term);
    CHECK(b.lsb == 0);
  }
}

}  // namespace
}  // namespace glc
