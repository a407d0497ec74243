#include "harness/compare/heatmap.h"

#include <algorithm>
#include <cmath>

namespace glc {
namespace {

std::uint8_t dim_luminance(const std::uint8_t* rgba) {
  const double luminance = 0.2126 * rgba[0] + 0.7152 * rgba[1] + 0.0722 * rgba[2];
  return static_cast<std::uint8_t>(std::lround(luminance / 4));
}

void set_rgb(std::uint8_t* out, std::array<std::uint8_t, 3> rgb) {
  out[0] = rgb[0];
  out[1] = rgb[1];
  out[2] = rgb[2];
  out[3] = 255;
}

}  // namespace

std::array<std::uint8_t, 3> heat_colour(double t) {
  static constexpr std::array<std::array<double, 3>, 5> kStops = {
      {{0, 0, 255}, {0, 255, 255}, {0, 255, 0}, {255, 255, 0}, {255, 0, 0}}};
  const double u = std::clamp(t, 0.0, 1.0) * (kStops.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(u), kStops.size() - 2);
  const double f = u - static_cast<double>(i);
  std::array<std::uint8_t, 3> rgb{};
  for (int c = 0; c < 3; ++c)
    rgb[c] = static_cast<std::uint8_t>(std::lround(kStops[i][c] * (1 - f) + kStops[i + 1][c] * f));
  return rgb;
}

Image heatmap(const Image& expected, const CompareResult& result) {
  Image out(result.width, result.height);
  const double scale = std::max(1, result.stats.max_difference);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      const std::size_t i = out.index(x, y);
      std::uint8_t* p = out.pixel(x, y);
      if (result.undefined_mask[i]) {
        set_rgb(p, {255, 0, 255});
      } else if (result.difference[i] == 0) {
        const std::uint8_t l = dim_luminance(expected.pixel(x, y));
        set_rgb(p, {l, l, l});
      } else {
        set_rgb(p, heat_colour(result.difference[i] / scale));
      }
    }
  }
  return out;
}

}  // namespace glc
