#include "harness/compare/compare.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "harness/compare/heatmap.h"

namespace glc {
namespace {

Image filled(int w, int h, std::uint8_t value) {
  Image image(w, h);
  for (std::size_t i = 0; i < image.rgba8.size(); ++i) image.rgba8[i] = i % 4 == 3 ? 255 : value;
  return image;
}

void set(Image& image, int x, int y, std::uint8_t value) {
  std::uint8_t* p = image.pixel(x, y);
  p[0] = p[1] = p[2] = value;
}

// Columns x < split are white, the rest black; the edge mask marks the two columns at the split.
Image half_white(int w, int h, int split) {
  Image image = filled(w, h, 0);
  image.edge_mask.assign(static_cast<std::size_t>(w) * h, 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < split; ++x) set(image, x, y, 255);
    image.edge_mask[image.index(split - 1, y)] = 1;
    image.edge_mask[image.index(split, y)] = 1;
  }
  return image;
}

TEST_CASE("identical images pass with infinite PSNR and zero statistics") {
  const Image a = filled(8, 4, 100);
  const CompareResult r = compare(a, a, {1, 1});
  CHECK(r.verdict == Verdict::pass);
  CHECK(r.stats.max_difference == 0);
  CHECK(r.stats.mean == 0);
  CHECK(r.stats.rmse == 0);
  CHECK(std::isinf(r.stats.psnr));
  CHECK(r.stats.compared == 32);
}

TEST_CASE("one pixel over the threshold fails with exact statistics") {
  const Image e = filled(8, 4, 100);
  Image a = e;
  a.pixel(5, 2)[1] = 103;  // green channel differs by 3 LSB
  const CompareResult r = compare(e, a, {1, 1});
  CHECK(r.verdict == Verdict::fail);  // no edge mask: eligible, but no neighbour has green 103
  CHECK(r.stats.max_difference == 3);
  CHECK(r.stats.worst.x == 5);
  CHECK(r.stats.worst.y == 2);
  CHECK(r.stats.worst.expected[1] == 100);
  CHECK(r.stats.worst.actual[1] == 103);
  CHECK(r.stats.mean == Approx(3.0 / 128));
  CHECK(r.stats.rmse == Approx(std::sqrt(9.0 / 128)));
  CHECK(r.stats.psnr == Approx(20 * std::log10(255 / std::sqrt(9.0 / 128))));
  CHECK(r.stats.failing == 1);
  CHECK(r.stats.failing_share() == Approx(1.0 / 32));
  CHECK(r.error_mask[e.index(5, 2)] == 1);
  CHECK(r.error_mask[e.index(4, 2)] == 0);
}

TEST_CASE("a difference equal to the threshold matches") {
  const Image e = filled(4, 4, 100);
  Image a = e;
  a.pixel(1, 1)[0] = 101;
  CHECK(compare(e, a, {1, 0}).verdict == Verdict::pass);
  CHECK(compare(e, a, {0, 0}).verdict == Verdict::fail);
  CHECK(compare(e, a, {1, 0}).stats.max_difference == 1);
}

TEST_CASE("an edge shifted by one pixel is excused on edge pixels and reported") {
  const Image e = half_white(8, 4, 4);
  const Image a = half_white(8, 4, 5);  // one column more of white
  const CompareResult excused = compare(e, a, {1, 1});
  CHECK(excused.verdict == Verdict::warn);
  CHECK(excused.stats.over_threshold == 4);
  CHECK(excused.stats.edge_excused == 4);
  CHECK(excused.stats.failing == 0);
  CHECK(excused.excused_mask[e.index(4, 0)] == 1);
  const CompareResult strict = compare(e, a, {1, 0});
  CHECK(strict.verdict == Verdict::fail);
  CHECK(strict.stats.failing == 4);
}

TEST_CASE("a pixel off the reference's edge mask is never excused") {
  Image e = half_white(8, 4, 4);
  Image a = e;
  set(a, 1, 1, 0);    // inside the white half, far from the edge: a dark neighbour does not exist
  set(a, 6, 1, 255);  // inside the black half, two columns from the edge mask
  const CompareResult r = compare(e, a, {1, 2});
  CHECK(r.stats.failing == 2);
  CHECK(r.stats.edge_excused == 0);
}

TEST_CASE("the edge excuse needs a match in both directions") {
  // A one-pixel white line on the edge mask that the actual image lacks: each black actual
  // pixel has a black neighbour in the expected image, but the white expected pixel has no white
  // neighbour in the actual image.
  Image e = filled(8, 4, 0);
  e.edge_mask.assign(32, 0);
  for (int y = 0; y < 4; ++y) {
    set(e, 3, y, 255);
    e.edge_mask[e.index(3, y)] = 1;
  }
  Image a = filled(8, 4, 0);
  const CompareResult r = compare(e, a, {1, 1});
  CHECK(r.verdict == Verdict::fail);
  CHECK(r.stats.failing == 4);
}

TEST_CASE("undefined pixels are excluded and counted") {
  Image e = filled(4, 4, 10);
  e.undefined_mask.assign(16, 0);
  e.undefined_mask[e.index(2, 3)] = 1;
  Image a = e;
  a.pixel(2, 3)[2] = 250;
  const CompareResult r = compare(e, a, {1, 1});
  CHECK(r.verdict == Verdict::pass);
  CHECK(r.stats.undefined == 1);
  CHECK(r.stats.compared == 15);
  CHECK(r.stats.max_difference == 0);
}

TEST_CASE("different sizes are a size mismatch, not a comparison") {
  const CompareResult r = compare(filled(4, 4, 0), filled(4, 5, 0), {});
  CHECK(r.verdict == Verdict::size_mismatch);
  CHECK(r.stats.compared == 0);
}

TEST_CASE("the heat ramp runs from blue through green to red") {
  using C = std::array<std::uint8_t, 3>;
  CHECK(heat_colour(0) == C{0, 0, 255});
  CHECK(heat_colour(0.5) == C{0, 255, 0});
  CHECK(heat_colour(1) == C{255, 0, 0});
  CHECK(heat_colour(2) == C{255, 0, 0});
}

TEST_CASE("the heatmap colours the largest difference red and dims matching pixels") {
  const Image e = filled(4, 4, 200);
  Image a = e;
  a.pixel(1, 2)[0] = 100;
  const Image h = heatmap(e, compare(e, a, {1, 0}));
  CHECK(h.pixel(1, 2)[0] == 255);
  CHECK(h.pixel(1, 2)[1] == 0);
  CHECK(h.pixel(0, 0)[0] == 50);  // luminance 200 at a quarter
  CHECK(h.pixel(0, 0)[0] == h.pixel(0, 0)[2]);
}

}  // namespace
}  // namespace glc

TEST_CASE("coverage mismatch counts pixels drawn in exactly one image", "[compare]") {
  glc::Image a(4, 1), b(4, 1);              // all (0, 0, 0, 0): GL's default clear colour
  a.pixel(0, 0)[3] = 255;                   // drawn black in a only
  a.pixel(1, 0)[0] = b.pixel(1, 0)[0] = 9;  // drawn in both, shading differs: not coverage
  a.pixel(1, 0)[3] = b.pixel(1, 0)[3] = 255;
  b.pixel(2, 0)[1] = 1;  // drawn in b only
  CHECK(glc::count_coverage_mismatch(a, b, {0, 0, 0, 0}) == 2);
  CHECK(glc::count_coverage_mismatch(a, a, {0, 0, 0, 0}) == 0);
  CHECK(glc::count_coverage_mismatch(a, glc::Image(3, 1), {0, 0, 0, 0}) == -1);
}
