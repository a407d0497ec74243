// The fast path's two ways of evaluating TriangleCoverage::covers() (spec 3.5.1, rasterizer.h)
// for a whole row: the same double operations per pixel with the row's terms hoisted, and, on an
// integer grid, the run of covered pixels solved from the edge functions exactly.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "reference_impl/rasterizer.h"

namespace glc {
namespace {

// Grid units per pixel (rasterizer.cpp).
double units_per_pixel(const CoverageProfile& p) {
  return p.subpixel_bits == 0 ? 1.0 : std::ldexp(1.0, p.subpixel_bits);
}

std::int64_t floor_div(std::int64_t a, std::int64_t b) {  // b > 0
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

std::int64_t ceil_div(std::int64_t a, std::int64_t b) {  // b > 0
  return -floor_div(-a, b);
}

}  // namespace

// inside() of each edge at every centre of the row, e.sign * cross(e.from, e.to, p) expanded:
// (to.x - from.x) (p.y - from.y) is the row's, (to.y - from.y) (p.x - from.x) the pixel's.
void TriangleCoverage::cover_row(int pixel_y, int x0, int x1, std::uint8_t* mask) const {
  const double py = grid_pixel_centre(pixel_y, profile_);
  const double unit = units_per_pixel(profile_);
  const double c0 = grid_pixel_centre(0, profile_);
  const int n = x1 - x0 + 1;
  for (int i = 0; i < n; ++i) mask[i] = 1;
  for (const Edge& e : edges_) {
    const double row = (e.to.x - e.from.x) * (py - e.from.y);
    const double dy = e.to.y - e.from.y;
    const bool ties = e.ties_inside;
    for (int i = 0; i < n; ++i) {
      const double px = (x0 + i) * unit + c0;
      const double value = e.sign * (row - dy * (px - e.from.x));
      mask[i] &= static_cast<std::uint8_t>((value > 0) | ((value == 0) & ties));
    }
  }
}

bool TriangleCoverage::integer_grid(int width, int height) const {
  constexpr double kLimit = 16777216.0;  // 2^24: products of differences stay below 2^53
  // Unsnapped coordinates are not integers; beyond 24 bits a pixel is too many grid units.
  if (profile_.subpixel_bits <= 0 || profile_.subpixel_bits > 24) return false;
  const double unit = units_per_pixel(profile_);
  if ((std::max(width, height) + 1.0) * unit + grid_pixel_centre(0, profile_) > kLimit)
    return false;
  for (const GridPoint& p : v_)
    if (!(std::abs(p.x) <= kLimit && std::abs(p.y) <= kLimit)) return false;
  return true;
}

// On an integer grid each edge's value at pixel x of the row is the exact integer
// K + m x, K = sign ((to.x - from.x) (p.y - from.y) - (to.y - from.y) (c0 - from.x)) and
// m = -sign (to.y - from.y) unit, where c0 is pixel 0's centre; covers() computes the same
// value in doubles without rounding. The centre is inside when the value is > 0, or >= 0 when the
// edge takes ties: K + m x >= t with t = 0 or 1, a bound on x.
PixelRun TriangleCoverage::covered_run(int pixel_y, int x0, int x1) const {
  // grid_pixel_centre() in integers: pixel i's centre is i unit + c0.
  const std::int64_t unit = std::int64_t(1) << profile_.subpixel_bits;
  const std::int64_t c0 = profile_.snap_at_pixel_centre_offset ? 0 : unit / 2;
  const std::int64_t py = pixel_y * unit + c0;
  std::int64_t first = x0, last = x1;
  for (const Edge& e : edges_) {
    const auto fx = static_cast<std::int64_t>(e.from.x), fy = static_cast<std::int64_t>(e.from.y);
    const auto tx = static_cast<std::int64_t>(e.to.x), ty = static_cast<std::int64_t>(e.to.y);
    const std::int64_t sign = e.sign > 0 ? 1 : -1;
    const std::int64_t K = sign * ((tx - fx) * (py - fy) - (ty - fy) * (c0 - fx));
    const std::int64_t m = -sign * (ty - fy) * unit;
    const std::int64_t t = e.ties_inside ? 0 : 1;
    if (m == 0) {
      if (K < t) return {};
    } else if (m > 0) {
      first = std::max(first, ceil_div(t - K, m));
    } else {
      last = std::min(last, floor_div(K - t, -m));
    }
  }
  if (last < first) return {};
  return {static_cast<int>(first), static_cast<int>(last)};
}

}  // namespace glc
