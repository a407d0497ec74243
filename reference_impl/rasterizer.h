// Triangle rasterization (OpenGL 2.1 spec 3.5.1): which pixel centres a triangle covers.
// Pixel (i, j) has its centre at (i + 1/2, j + 1/2) in window coordinates (spec 3.1). Coverage
// follows a CoverageProfile: window x and y are first snapped to a sub-pixel grid, then three
// edge functions are evaluated exactly at each pixel centre inside the triangle's bounding box;
// a centre exactly on an edge is decided by the profile's tie rule, which makes two triangles
// sharing an edge produce each of its pixels exactly once (spec 3.5.1 requires this).
// On a snapped grid the coordinates are integers; held in doubles they stay below 2^26 for
// framebuffers up to 2^18 pixels wide, so every edge function is computed exactly.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>

#include "reference_impl/coverage_profile.h"

namespace glc {

// A window position on the profile's grid: integer sub-pixel units when the profile snaps (in
// a frame shifted by 1/2 when it snaps x - 1/2, y - 1/2), plain window coordinates otherwise.
struct GridPoint {
  double x = 0, y = 0;
  bool operator==(const GridPoint&) const = default;
};

// Snap one window coordinate: round((c - o) * 2^bits) to nearest, ties to even, with o = 1/2
// or 0 (docs/mesa-notes.md: llvmpipe computes fl(c - 1/2) in the vertex's precision, then rounds).
// std::nearbyint rounds to even in the default rounding mode.
template <typename Real>
double snap(Real c, const CoverageProfile& profile) {
  if (profile.subpixel_bits == 0) return static_cast<double>(c);
  const Real offset = profile.snap_at_pixel_centre_offset ? Real(0.5) : Real(0);
  const Real scale = std::ldexp(Real(1), profile.subpixel_bits);
  return static_cast<double>(std::nearbyint((c - offset) * scale));
}

template <typename Real>
GridPoint snap_point(Real x, Real y, const CoverageProfile& profile) {
  return {snap(x, profile), snap(y, profile)};
}

// The grid point a snapping profile rounds c to the other way, when (c - o) 2^bits lies within
// `slack` grid units of a half step: a GL that computes window positions in float may land on
// either side of it. Nothing when the profile does not snap or the rounding is clear.
template <typename Real>
std::optional<double> other_snap(Real c, const CoverageProfile& profile, double slack) {
  if (profile.subpixel_bits == 0) return std::nullopt;
  const double offset = profile.snap_at_pixel_centre_offset ? 0.5 : 0.0;
  const double scaled = (static_cast<double>(c) - offset) * std::ldexp(1.0, profile.subpixel_bits);
  const double below = std::floor(scaled);
  if (!(std::abs(scaled - below - 0.5) <= slack)) return std::nullopt;
  const double chosen = snap(c, profile);
  return chosen == below ? below + 1 : below;
}

// Pixel centres on the grid, and grid points back in window coordinates.
double grid_pixel_centre(int pixel, const CoverageProfile& profile);
double grid_to_window(double grid, const CoverageProfile& profile);

struct PixelBox {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // inclusive; empty when x1 < x0 or y1 < y0
};

struct PixelRun {
  int first = 0, last = -1;  // inclusive
};

// One triangle's coverage: orientation made counter-clockwise, one edge function and tie
// decision per edge.
class TriangleCoverage {
 public:
  TriangleCoverage(const std::array<GridPoint, 3>& vertices, const CoverageProfile& profile);

  // Zero area on the grid: nothing is covered, whatever the tie rule says.
  bool empty() const { return empty_; }
  // The pixels whose centres lie in the triangle's bounding box, clipped to width x height.
  PixelBox bounds(int width, int height) const;
  bool covers(int pixel_x, int pixel_y) const;
  // covers(x, pixel_y) for x = x0 .. x1 into mask[x - x0] (1 covered, 0 not), with the same
  // operations per pixel and the terms that depend only on the row computed once (the fast path,
  // fast_fragments.h).
  void cover_row(int pixel_y, int x0, int x1, std::uint8_t* mask) const;
  // Whether every edge function covers() evaluates on a width x height framebuffer is an
  // integer small enough for its doubles to be exact: a snapping profile, finite vertices and
  // pixel centres within 2^24 grid units of the origin.
  bool integer_grid(int width, int height) const;
  // With integer_grid(): the covered pixels of row pixel_y within [x0, x1], first to last (a
  // triangle meets a row in one run), solved from the same edge functions in exact integer
  // arithmetic, so the run is exactly the pixels covers() accepts. Empty when last < first.
  PixelRun covered_run(int pixel_y, int x0, int x1) const;

 private:
  struct Edge {
    GridPoint from, to;  // lexicographic order, so a shared edge is evaluated identically
    double sign = 1;     // +1 when from->to runs counter-clockwise around the triangle
    bool ties_inside = false;
  };
  static Edge make_edge(GridPoint a, GridPoint b, const CoverageProfile& profile);
  bool inside(const Edge& e, GridPoint p) const;

  std::array<GridPoint, 3> v_;
  std::array<Edge, 3> edges_;
  CoverageProfile profile_;
  bool empty_ = false;
};

// Visit every covered pixel of the triangle, bottom row first, left to right.
template <typename Visit>
void rasterize_triangle(const TriangleCoverage& triangle, int width, int height, Visit&& visit) {
  if (triangle.empty()) return;
  const PixelBox box = triangle.bounds(width, height);
  for (int y = box.y0; y <= box.y1; ++y)
    for (int x = box.x0; x <= box.x1; ++x)
      if (triangle.covers(x, y)) visit(x, y);
}

}  // namespace glc
