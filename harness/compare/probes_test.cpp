// Probes find the worst pixel of their rectangle, ignore alpha for rgb, and refuse to probe
// outside the image.
#include "harness/compare/probes.h"

#include <catch2/catch.hpp>

namespace glc {
namespace {

Image filled(int w, int h, std::array<std::uint8_t, 4> rgba) {
  Image image;
  image.width = w;
  image.height = h;
  for (int i = 0; i < w * h; ++i) image.rgba8.insert(image.rgba8.end(), rgba.begin(), rgba.end());
  return image;
}

TEST_CASE("a probe passes within its tolerance and reports its worst pixel") {
  Image image = filled(8, 4, {100, 150, 200, 255});
  image.pixel(5, 2)[1] = 153;  // 3 LSB off in green, at window (5, 2)
  PixelProbe at{.x0 = 1, .y0 = 1, .x1 = 1, .y1 = 1, .rgba = {100, 150, 200, 255}};
  CHECK(check_probe(image, at).passed);
  PixelProbe region{.x0 = 0, .y0 = 0, .x1 = 7, .y1 = 3, .rgba = {100, 150, 200, 255}};
  ProbeOutcome o = check_probe(image, region);
  CHECK_FALSE(o.passed);
  CHECK(o.difference == 3);
  CHECK(o.x == 5);
  CHECK(o.y == 2);
  CHECK(o.observed == std::array<int, 4>{100, 153, 200, 255});
  region.tolerance = 3;
  CHECK(check_probe(image, region).passed);
}

TEST_CASE("an rgb probe ignores alpha; a probe off the image is reported, not read") {
  const Image image = filled(4, 4, {10, 10, 10, 0});
  PixelProbe rgb{
      .x0 = 0, .y0 = 0, .x1 = 3, .y1 = 3, .rgba = {10, 10, 10, 255}, .check_alpha = false};
  CHECK(check_probe(image, rgb).passed);
  rgb.check_alpha = true;
  CHECK(check_probe(image, rgb).difference == 255);
  const PixelProbe off{.x0 = 2, .y0 = 2, .x1 = 4, .y1 = 3};
  CHECK(check_probe(image, off).outside);
  CHECK_FALSE(check_probe(image, off).passed);
}

}  // namespace
}  // namespace glc
