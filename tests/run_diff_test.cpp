#include <catch2/catch.hpp>

#include "harness/image/png_io.h"
#include "tests/run_helpers.h"

namespace glc::test {
namespace {

Image grey(int w, int h, std::uint8_t v) {
  Image image(w, h);
  for (std::size_t i = 0; i < image.rgba8.size(); ++i) image.rgba8[i] = i % 4 == 3 ? 255 : v;
  return image;
}

std::string q(const fs::path& p) {
  return "'" + p.string() + "'";
}

TEST_CASE("diff: idiff exit codes for pass warn fail size mismatch and file error") {
  const fs::path dir = fresh_dir("diff");
  const Image a = grey(16, 16, 100);
  Image b = a;
  b.pixel(3, 4)[0] = 110;           // 10 LSB
  Image edge = grey(16, 16, 0);     // columns 0..7 white
  Image shifted = grey(16, 16, 0);  // columns 0..8 white: the edge moved by one pixel
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 9; ++x) {
      if (x < 8) std::fill_n(edge.pixel(x, y), 3, 255);
      std::fill_n(shifted.pixel(x, y), 3, 255);
    }
  write_png((dir / "a.png").string(), a);
  write_png((dir / "b.png").string(), b);
  write_png((dir / "edge.png").string(), edge);
  write_png((dir / "shifted.png").string(), shifted);
  write_png((dir / "small.png").string(), grey(8, 16, 100));

  CHECK(run_glconform("diff " + q(dir / "a.png") + " " + q(dir / "a.png")).exit_code == 0);
  const CommandResult fail =
      run_glconform("diff " + q(dir / "a.png") + " " + q(dir / "b.png") + " -o " +
                    q(dir / "heat.png") + " --mask " + q(dir / "mask.png"));
  CHECK(fail.exit_code == 2);
  CHECK_THAT(fail.output, Catch::Contains("max difference 10 LSB at (3, 4)"));
  CHECK(read_png((dir / "heat.png").string()).width == 16);
  CHECK(read_png((dir / "mask.png").string()).pixel(3, 4)[0] == 255);
  CHECK(run_glconform("diff " + q(dir / "a.png") + " " + q(dir / "b.png") + " --threshold 10")
            .exit_code == 0);
  CHECK(run_glconform("diff " + q(dir / "edge.png") + " " + q(dir / "shifted.png")).exit_code == 2);
  const CommandResult warn =
      run_glconform("diff " + q(dir / "edge.png") + " " + q(dir / "shifted.png") + " --edge 1");
  CHECK(warn.exit_code == 1);
  CHECK_THAT(warn.output, Catch::Contains("16 excused on edges"));
  CHECK(run_glconform("diff " + q(dir / "a.png") + " " + q(dir / "small.png")).exit_code == 3);
  CHECK(run_glconform("diff " + q(dir / "a.png") + " " + q(dir / "none.png")).exit_code == 4);
}

}  // namespace
}  // namespace glc::test
