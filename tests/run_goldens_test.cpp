#include <catch2/catch.hpp>

#include "harness/image/png_io.h"
#include "tests/run_helpers.h"

namespace glc::test {
namespace {

TEST_CASE("goldens: missing then refused in CI then written atomically then exact then changed") {
  const fs::path dir = fresh_dir("goldens");
  write_text(dir / "cases/demo/lit.yaml", sphere_case());
  const std::string args = "'" + (dir / "cases").string() + "' --cases-root '" +
                           (dir / "cases").string() + "' --goldens '" + (dir / "goldens").string() +
                           "'";
  const CommandResult missing = run_glconform("goldens --check " + args);
  CHECK(missing.exit_code == 1);
  CHECK_THAT(missing.output, Catch::Contains("MISSING"));

  const CommandResult refused = run_glconform("goldens --update " + args, "CI=true");
  CHECK(refused.exit_code == 2);
  CHECK_THAT(refused.output, Catch::Contains("CI=true"));
  CHECK_FALSE(fs::exists(dir / "goldens"));

  const CommandResult updated = run_glconform("goldens --update " + args, "CI=");
  INFO(updated.output);
  CHECK(updated.exit_code == 0);
  CHECK_THAT(updated.output, Catch::Contains("new "));
  CHECK_THAT(updated.output, Catch::Contains("2 goldens written"));
  REQUIRE(fs::exists(dir / "goldens/demo/lit.png"));
  REQUIRE(fs::exists(dir / "goldens/demo/lit.phong.png"));  // lit and smooth: Phong too
  for (const auto& entry : fs::directory_iterator(dir / "goldens/demo"))
    CHECK(entry.path().extension() == ".png");  // no temporary left behind

  CHECK(run_glconform("goldens --check " + args).exit_code == 0);
  CHECK_THAT(run_glconform("goldens --update " + args, "CI=").output,
             Catch::Contains("0 goldens written, 2 unchanged"));

  Image golden = read_png((dir / "goldens/demo/lit.png").string());
  golden.pixel(16, 16)[1] ^= 1;  // one LSB: goldens compare exactly
  write_png((dir / "goldens/demo/lit.png").string(), golden);
  const CommandResult changed = run_glconform("goldens --check " + args);
  CHECK(changed.exit_code == 1);
  CHECK_THAT(changed.output, Catch::Contains("DIFFERS"));
  CHECK_THAT(changed.output, Catch::Contains("1 pixels differ; max difference 1 LSB at (16, 16)"));
}

TEST_CASE("goldens --update reads CI as CI tools do: any value but empty, 0 or false") {
  const fs::path dir = fresh_dir("goldens_ci");
  write_text(dir / "cases/demo/flat.yaml",
             "size: [4, 4]\ndraws:\n  - primitive: triangles\n    vertices:\n"
             "      - {position: [-1, -1, 0]}\n      - {position: [1, -1, 0]}\n"
             "      - {position: [0, 1, 0]}\n");
  const std::string args = "'" + (dir / "cases").string() + "' --cases-root '" +
                           (dir / "cases").string() + "' --goldens '" + (dir / "goldens").string() +
                           "'";
  for (const char* ci : {"CI=1", "CI=yes", "CI=TRUE", "CI=woodpecker"}) {
    INFO(ci);
    const CommandResult refused = run_glconform("goldens --update " + args, ci);
    CHECK(refused.exit_code == 2);
    CHECK_THAT(refused.output, Catch::Contains("refused because " + std::string(ci)));
    CHECK_FALSE(fs::exists(dir / "goldens"));
  }
  for (const char* not_ci : {"CI=0", "CI=false", "CI=False", "CI="}) {
    INFO(not_ci);
    fs::remove_all(dir / "goldens");
    CHECK(run_glconform("goldens --update " + args, not_ci).exit_code == 0);
    CHECK(fs::exists(dir / "goldens/demo/flat.png"));
  }
}

}  // namespace
}  // namespace glc::test
