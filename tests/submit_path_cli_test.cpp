// The submit paths from the command line (docs/case-format.md "Backends"): BACKEND@PATH renders
// and compares like any backend name, through the worker unchanged; a malformed one is bad input
// (exit 2) with the reason, in an option and in a case.
#include <catch2/catch.hpp>

#include "tests/run_helpers.h"

namespace glc::test {
namespace {

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

TEST_CASE("submit paths: render and run take BACKEND@PATH, and paths agree with immediate mode") {
  const fs::path dir = fresh_dir("submit_paths");
  write_text(dir / "cases/demo/sphere.yaml",
             sphere_case("expect:\n  compare:\n"
                         "    - {expected: osmesa, actual: osmesa@vbo, threshold: 0, edge: 0}\n"
                         "    - {expected: reference, actual: osmesa@display_list}\n"));
  const CommandResult render =
      run_glconform("render " + quoted(dir / "cases/demo/sphere.yaml") +
                    " --backend osmesa@arrays -o " + quoted(dir / "arrays.png"));
  INFO(render.output);
  CHECK(render.exit_code == 0);
  CHECK_THAT(render.output, Catch::StartsWith("osmesa@arrays: llvmpipe"));
  CHECK(fs::file_size(dir / "arrays.png") > 0);

  const CommandResult run = run_glconform("run " + quoted(dir / "cases") + " --cases-root " +
                                          quoted(dir / "cases") + " --out " + quoted(dir / "out"));
  INFO(run.output);
  CHECK(run.exit_code == 0);
  CHECK_THAT(run.output, Catch::Contains("osmesa vs osmesa@vbo"));
  CHECK_THAT(run.output, Catch::Contains("reference[quads v1-v3] vs osmesa@display_list"));
  CHECK(fs::exists(dir / "out/images/demo/sphere/osmesa_vbo.png"));
  CHECK(fs::exists(dir / "out/images/demo/sphere/reference.quads-v1-v3.png"));
}

TEST_CASE("submit paths: a bad path or a backend that takes none is bad input, exit 2") {
  const fs::path dir = fresh_dir("submit_paths_bad");
  write_text(dir / "cases/demo/sphere.yaml", sphere_case());
  const std::string case_file = quoted(dir / "cases/demo/sphere.yaml");
  const CommandResult render =
      run_glconform("render " + case_file + " --backend osmesa@strips -o " + quoted(dir / "x.png"));
  INFO(render.output);
  CHECK(render.exit_code == 2);
  CHECK_THAT(render.output,
             Catch::Contains("'osmesa@strips': unknown submit path 'strips' (known: arrays, vbo, "
                             "display_list; the plain name 'osmesa' is immediate mode)"));
  CHECK_FALSE(fs::exists(dir / "x.png"));

  const CommandResult run =
      run_glconform("run " + quoted(dir / "cases") + " --cases-root " + quoted(dir / "cases") +
                    " --out " + quoted(dir / "out") + " --backends glsl-phong@vbo");
  INFO(run.output);
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.output, Catch::Contains("'glsl-phong@vbo': glsl-phong takes no submit path"));

  write_text(dir / "cases/demo/bad.yaml",
             sphere_case("expect:\n  compare:\n    - {actual: osmesa@immediate}\n"));
  const CommandResult loaded =
      run_glconform("run " + quoted(dir / "cases/demo/bad.yaml") + " --cases-root " +
                    quoted(dir / "cases") + " --out " + quoted(dir / "out2"));
  INFO(loaded.output);
  CHECK(loaded.exit_code == 2);
  // The case loader's FILE:LINE:COL, at the value: which half of the name is wrong, with the
  // names a case may write.
  CHECK_THAT(loaded.output,
             Catch::Contains("bad.yaml:17:16: 'osmesa@immediate': immediate mode is the plain "
                             "name 'osmesa' (expected one of: reference,"));
  CHECK_THAT(loaded.output, Catch::Contains("osmesa@display_list"));

  // A backend that takes no path, in a case file: said so, with those that do.
  write_text(dir / "cases/demo/bad.yaml",
             sphere_case("expect:\n  compare:\n    - {actual: glsl-gouraud@vbo}\n"));
  const CommandResult no_path =
      run_glconform("run " + quoted(dir / "cases/demo/bad.yaml") + " --cases-root " +
                    quoted(dir / "cases") + " --out " + quoted(dir / "out3"));
  INFO(no_path.output);
  CHECK(no_path.exit_code == 2);
  CHECK_THAT(no_path.output,
             Catch::Contains("bad.yaml:17:16: backend 'glsl-gouraud' takes no submit path "
                             "('glsl-gouraud@vbo'); the backends that do: 'osmesa', "
                             "'osmesa-softpipe', 'egl'"));
  CHECK_FALSE(fs::exists(dir / "out3/results.json"));
  CHECK_FALSE(fs::exists(dir / "out2/results.json"));
}

}  // namespace
}  // namespace glc::test
