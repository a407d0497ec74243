// Hand-derived probes (expect.probes, cases/README.md) through the real program: a failing probe
// is a probe-fail in every report, with Expected, Observed, where and the derivation, whatever
// the images' agreement; and a golden, however exact, neither hides one nor is written from a
// render that fails one.
#include <catch2/catch.hpp>

#include "tests/run_helpers.h"

namespace glc::test {
namespace {

// Light 0 behind the viewer's back: the quad facing +z gets the ambient floor only.
// 0.2 * 0.2 = 0.04 -> round(10.2) = 10 (spec 2.14.1: e + a_cm * a_cs, n . VP < 0 for light 0).
std::string quad_case(const std::string& probe) {
  return "size: [16, 16]\nenable: [lighting]\nlights: [{index: 0, position: [0, 0, -1, 0]}]\n"
         "expect:\n  probes:\n    - " +
         probe +
         "\ndraws:\n  - primitive: quads\n    vertices:\n      - {position: [-1, -1, 0]}\n"
         "      - {position: [1, -1, 0]}\n      - {position: [1, 1, 0]}\n"
         "      - {position: [-1, 1, 0]}\n";
}

const char* kRight =
    R"p({region: [2, 2, 13, 13], rgb: [10, 10, 10], why: "0.2 * 0.2 = 0.04 -> 10"})p";
const char* kWrong =
    R"p({at: [8, 8], rgb: [214, 214, 214], why: "0.04 + 0.8 * (n.VP = 1) -> 214 (sign slip)"
})p";

TEST_CASE("a failing probe is a probe-fail with Expected, Observed and the derivation") {
  const fs::path dir = fresh_dir("probes_run");
  write_text(dir / "cases/p/right.yaml", quad_case(kRight));
  write_text(dir / "cases/p/wrong.yaml", quad_case(kWrong));
  const std::string out = (dir / "out").string();
  const CommandResult right = run_glconform("run '" + (dir / "cases/p/right.yaml").string() +
                                            "' --backends reference,osmesa --out '" + out + "'");
  INFO(right.output);
  CHECK(right.exit_code == 0);
  CHECK_THAT(read_text(dir / "out/results.json"), Catch::Contains("\"passed\": true"));

  const CommandResult wrong = run_glconform("run '" + (dir / "cases/p/wrong.yaml").string() +
                                            "' --backends reference,osmesa --out '" + out +
                                            "' --junit '" + out + "/junit.xml'");
  INFO(wrong.output);
  CHECK(wrong.exit_code == 1);  // reference and osmesa agree exactly: only the probe fails
  const std::string results = read_text(dir / "out/results.json");
  CHECK_THAT(results, Catch::Contains("\"status\": \"probe-fail\""));
  CHECK_THAT(results,
             Catch::Contains("probe at (8, 8) on reference: expected (214, 214, 214), observed "
                             "(10, 10, 10), 204 LSB over a tolerance of 1; why: 0.04 + 0.8"));
  CHECK_THAT(results, Catch::Contains("\"observed\": ["));
  CHECK_THAT(read_text(dir / "out/junit.xml"),
             Catch::Contains("<failure message=\"probe at (8, 8)"));
  CHECK_THAT(read_text(dir / "out/report.html"), Catch::Contains("probe-fail"));
}

TEST_CASE("a probe's shading says which renders it is checked on") {
  const fs::path dir = fresh_dir("probes_shading");
  // Wrong for every render, but stated for per-fragment lighting only: reference and osmesa
  // light per vertex, so it is not checked on them; reference-phong lights per fragment.
  write_text(dir / "cases/p/s.yaml",
             quad_case(R"p({at: [8, 8], rgb: [99, 99, 99], shading: fragment, why: "x"})p"));
  const std::string run = "run '" + (dir / "cases/p/s.yaml").string() + "' --out '" +
                          (dir / "out").string() + "' --backends ";
  const CommandResult vertex = run_glconform(run + "reference,osmesa");
  INFO(vertex.output);
  CHECK(vertex.exit_code == 0);
  const CommandResult fragment = run_glconform(run + "reference-phong,glsl-phong");
  INFO(fragment.output);
  CHECK(fragment.exit_code == 1);
  CHECK_THAT(fragment.output, Catch::Contains("probe at (8, 8) on reference-phong"));
}

TEST_CASE(
    "goldens: a render that fails a probe is not written, and an exact golden does not hide it") {
  const fs::path dir = fresh_dir("probes_goldens");
  write_text(dir / "cases/p/q.yaml", quad_case(kRight));
  const std::string args = "'" + (dir / "cases").string() + "' --cases-root '" +
                           (dir / "cases").string() + "' --goldens '" + (dir / "goldens").string() +
                           "'";
  REQUIRE(run_glconform("goldens --update " + args, "CI=").exit_code == 0);
  REQUIRE(run_glconform("goldens --check " + args).exit_code == 0);
  // The golden still matches the render exactly; the probe now says the render is wrong.
  write_text(dir / "cases/p/q.yaml", quad_case(kWrong));
  const CommandResult check = run_glconform("goldens --check " + args);
  INFO(check.output);
  CHECK(check.exit_code == 1);
  CHECK_THAT(check.output, Catch::Contains("PROBE FAILS"));
  CHECK_THAT(check.output, Catch::Contains("2 goldens: 2 match exactly, 0 do not"));
  // A new case whose render fails its probe gets no golden.
  write_text(dir / "cases/p/new.yaml", quad_case(kWrong));
  const CommandResult update = run_glconform("goldens --update " + args, "CI=");
  CHECK(update.exit_code == 1);
  CHECK_FALSE(fs::exists(dir / "goldens/p/new.png"));
}

TEST_CASE("the loader refuses a probe outside the framebuffer or without one colour") {
  const fs::path dir = fresh_dir("probes_bad");
  const auto render = [&](const std::string& probe) {
    write_text(dir / "c.yaml", quad_case(probe));
    return run_glconform("render '" + (dir / "c.yaml").string() + "' --backend reference -o '" +
                         (dir / "c.png").string() + "'");
  };
  const CommandResult outside = render(R"p({at: [16, 0], rgb: [0, 0, 0], why: "x"})p");
  CHECK(outside.exit_code == 2);
  CHECK_THAT(outside.output, Catch::Contains("outside the 16 x 16 framebuffer"));
  const CommandResult both =
      render(R"p({at: [1, 1], rgb: [0, 0, 0], rgba: [0, 0, 0, 0], why: "x"})p");
  CHECK(both.exit_code == 2);
  CHECK_THAT(both.output, Catch::Contains("exactly one of 'rgba', 'rgb'"));
  const CommandResult no_why = render(R"p({at: [1, 1], rgb: [0, 0, 0]})p");
  CHECK(no_why.exit_code == 2);
  CHECK_THAT(no_why.output, Catch::Contains("why"));
}

}  // namespace
}  // namespace glc::test
