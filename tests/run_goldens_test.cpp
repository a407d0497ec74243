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

}  // namespace
}  // namespace glc::test
