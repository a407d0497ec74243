#include "reference_impl/rasterizer.h"

#include <algorithm>
#include <tuple>

namespace glc {

namespace {

// Grid units per pixel and the grid coordinate of pixel 0's centre.
double units_per_pixel(const CoverageProfile& p) {
  return p.subpixel_bits == 0 ? 1.0 : std::ldexp(1.0, p.subpixel_bits);
}

double centre_of_pixel_zero(const CoverageProfile& p) {
  if (p.subpixel_bits == 0) return 0.5;
  return p.snap_at_pixel_centre_offset ? 0.0 : units_per_pixel(p) / 2;
}

// Twice the signed area of (a, b, c): positive when counter-clockwise in GL's y-up frame.
double cross(GridPoint a, GridPoint b, GridPoint c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

bool lexicographically_before(GridPoint a, GridPoint b) {
  return std::tie(a.x, a.y) < std::tie(b.x, b.y);
}

}  // namespace

double grid_pixel_centre(int pixel, const CoverageProfile& profile) {
  return pixel * units_per_pixel(profile) + centre_of_pixel_zero(profile);
}

double grid_to_window(double grid, const CoverageProfile& profile) {
  if (profile.subpixel_bits == 0) return grid;
  const double offset = profile.snap_at_pixel_centre_offset ? 0.5 : 0.0;
  return grid / units_per_pixel(profile) + offset;
}

TriangleCoverage::TriangleCoverage(const std::array<GridPoint, 3>& vertices,
                                   const CoverageProfile& profile)
    : v_(vertices), profile_(profile) {
  const double twice_area = cross(v_[0], v_[1], v_[2]);
  empty_ = twice_area == 0;
  if (twice_area < 0) std::swap(v_[1], v_[2]);  // evaluate every triangle as counter-clockwise
  for (int i = 0; i < 3; ++i) edges_[i] = make_edge(v_[i], v_[(i + 1) % 3], profile_);
}

// The tie rule, for the edge a -> b of a counter-clockwise triangle (interior on its left).
// bottom_left (llvmpipe): a centre on the edge is inside when the edge is horizontal with the
// interior above it (dy = 0, dx > 0) or when the interior lies to its right (dy < 0).
// bottom_right (softpipe into an FBO): the horizontal case likewise, or interior to its left
// (dy > 0). Two triangles sharing an edge traverse it in opposite directions, so exactly one of
// them takes the centres lying on it.
TriangleCoverage::Edge TriangleCoverage::make_edge(GridPoint a, GridPoint b,
                                                   const CoverageProfile& profile) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const bool horizontal_below_interior = dy == 0 && dx > 0;
  const bool side = profile.fill_rule == CoverageProfile::FillRule::bottom_left ? dy < 0 : dy > 0;
  Edge e;
  e.ties_inside = horizontal_below_interior || side;
  if (lexicographically_before(b, a)) {
    e.from = b;
    e.to = a;
    e.sign = -1;
  } else {
    e.from = a;
    e.to = b;
  }
  return e;
}

bool TriangleCoverage::inside(const Edge& e, GridPoint p) const {
  const double value = e.sign * cross(e.from, e.to, p);
  return value > 0 || (value == 0 && e.ties_inside);
}

bool TriangleCoverage::covers(int pixel_x, int pixel_y) const {
  const GridPoint centre{grid_pixel_centre(pixel_x, profile_),
                         grid_pixel_centre(pixel_y, profile_)};
  return inside(edges_[0], centre) && inside(edges_[1], centre) && inside(edges_[2], centre);
}

PixelBox TriangleCoverage::bounds(int width, int height) const {
  const auto [min_x, max_x] = std::minmax({v_[0].x, v_[1].x, v_[2].x});
  const auto [min_y, max_y] = std::minmax({v_[0].y, v_[1].y, v_[2].y});
  const double unit = units_per_pixel(profile_);
  const double c0 = centre_of_pixel_zero(profile_);
  // Pixel i's centre is i * unit + c0; keep the pixels whose centres lie in [min, max]. The
  // clamp to [-1, size] comes before the conversion so that no vertex can overflow int.
  auto in_pixels = [&](double grid) { return (grid - c0) / unit; };
  auto to_int = [](double v, int size) {
    return static_cast<int>(std::clamp(v, -1.0, static_cast<double>(size)));
  };
  PixelBox box;
  box.x0 = std::max(0, to_int(std::ceil(in_pixels(min_x)), width));
  box.y0 = std::max(0, to_int(std::ceil(in_pixels(min_y)), height));
  box.x1 = std::min(width - 1, to_int(std::floor(in_pixels(max_x)), width));
  box.y1 = std::min(height - 1, to_int(std::floor(in_pixels(max_y)), height));
  return box;
}

}  // namespace glc
