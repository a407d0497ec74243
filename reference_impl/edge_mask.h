// The edge mask of one draw (docs/architecture.md "reference_impl/"): the pixels whose centre
// lies within one pixel of an edge across which the picture may jump, so that the comparer can
// tell a coverage difference (the drivers may place such an edge a sub-pixel step apart; spec
// 3.5.1 leaves the rule to them) from a shading difference. An edge is marked when only one
// drawn triangle of the draw has it on the snapped grid (the draw's outline), or when its two
// triangles carry different colours along it (flat shading, or a mesh whose faces do not
// share vertices, such as a cube's). An edge along the framebuffer's border is left out: no
// pixel lies beyond it, so coverage cannot differ there.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

#include "reference_impl/clipping.h"
#include "reference_impl/coverage_profile.h"
#include "reference_impl/geometry.h"
#include "reference_impl/rasterizer.h"

namespace glc {

template <typename Real>
class DrawEdges {
 public:
  // flat: the draw is flat shaded, so continuity along an edge is the provoking colour's.
  explicit DrawEdges(bool flat) : flat_(flat) {}

  // The three edges of a rasterized triangle, its vertices on the coverage grid and their
  // varyings; `flat_color` is the triangle's colour under flat shading.
  void add_triangle(const std::array<GridPoint, 3>& grid,
                    const std::array<const std::array<Real, kMaxVaryings>*, 3>& varyings,
                    bool front, const RVec4<Real>& flat_color) {
    for (int i = 0; i < 3; ++i) {
      int a = i, b = (i + 1) % 3;
      if (std::tie(grid[b].x, grid[b].y) < std::tie(grid[a].x, grid[a].y)) std::swap(a, b);
      Use& use = uses_[Key{grid[a].x, grid[a].y, grid[b].x, grid[b].y, front}];
      if (use.count++ == 0) {
        use.first = *varyings[a];
        use.second = *varyings[b];
        use.flat_color = flat_color;
        continue;
      }
      if (flat_ ? use.flat_color != flat_color
                : use.first != *varyings[a] || use.second != *varyings[b])
        use.discontinuous = true;
    }
  }

  // Sets edge[y * width + x] = 1 near every edge across which the picture may jump. `fast`
  // (RenderPath::fast) tests only the pixels of each row that can be within reach of the edge,
  // with the same test, so it marks the same pixels.
  void mark(const CoverageProfile& p, int width, int height, std::vector<std::uint8_t>& edge,
            bool fast = false) {
    for (const auto& [key, use] : uses_) {
      if (use.count == 2 && !use.discontinuous) continue;
      const auto& [ax, ay, bx, by, front] = key;
      const double x0 = grid_to_window(ax, p), y0 = grid_to_window(ay, p);
      const double x1 = grid_to_window(bx, p), y1 = grid_to_window(by, p);
      if (on_border(x0, x1, width) || on_border(y0, y1, height)) continue;
      if (fast)
        mark_near_segment_by_rows(x0, y0, x1, y1, width, height, edge);
      else
        mark_near_segment(x0, y0, x1, y1, width, height, edge);
    }
  }

  // Spec 3.5.1 decides a fragment whose centre lies exactly on an edge only where two polygons
  // share the edge: exactly one of them produces it. On the outline of a draw, and along a shared
  // edge whose two sides carry different colours, either outcome is GL. On a grid that snaps
  // (CoverageProfile::subpixel_bits > 0) a tie is exact and the profile's fill rule decides it;
  // without snapping the driver evaluates its edge functions on float window positions, so a
  // centre within rounding of such an edge may fall either way. Sets undefined[y * width + x] = 1
  // for the pixel centres within coverage_tie_radius() of those edges. With `shared_edges`, also
  // along a continuously shaded shared edge (the modelled softpipe crack, modelled_deviations.h).
  void mark_coverage_ties(const CoverageProfile& p, int width, int height,
                          std::vector<std::uint8_t>& undefined, bool shared_edges) const {
    if (p.subpixel_bits != 0) return;
    const double radius = coverage_tie_radius(width, height);
    for (const auto& [key, use] : uses_) {
      if (use.count == 2 && !use.discontinuous && !shared_edges) continue;
      const auto& [ax, ay, bx, by, front] = key;
      mark_near_segment_by_rows(grid_to_window(ax, p), grid_to_window(ay, p), grid_to_window(bx, p),
                                grid_to_window(by, p), width, height, undefined, radius);
    }
  }

  // Sets undefined for the pixel centres within coverage_tie_radius() of the segment a-b (window
  // coordinates), for a profile that does not snap: where a polygon's existence is a coin flip,
  // an unsnapped float rasterizer may produce the centres on its edges.
  static void mark_segment_ties(const CoverageProfile& p, double ax, double ay, double bx,
                                double by, int width, int height,
                                std::vector<std::uint8_t>& undefined) {
    if (p.subpixel_bits != 0) return;
    mark_near_segment_by_rows(ax, ay, bx, by, width, height, undefined,
                              coverage_tie_radius(width, height));
  }

  // How far from an edge a pixel centre counts as on it without snapping: 128 float ulps of the
  // framebuffer's larger side (2^-16 of it), above the rounding of a float window position and
  // of an edge function evaluated at a centre, and far below a pixel (6e-4 px on 40 x 40).
  static double coverage_tie_radius(int width, int height) {
    return std::ldexp(static_cast<double>(std::max({width, height, 1})), -16);
  }

 private:
  // An edge on the coverage grid, endpoints in lexicographic order, and the facing of the
  // triangles that share it. Met twice in one draw with the same facing and the same colours
  // on both sides, it is interior to a continuously shaded surface: moving it by a pixel
  // changes nothing visible.
  using Key = std::tuple<double, double, double, double, bool>;

  // What the first triangle to meet an edge carried along it, to tell a second one that meets
  // it with other colours from a continuation of the same surface.
  struct Use {
    int count = 0;
    bool discontinuous = false;
    std::array<Real, kMaxVaryings> first{}, second{};  // varyings at the lower, higher endpoint
    RVec4<Real> flat_color{Real(0)};
  };

  // Both ends within a sub-pixel step (1/256) of the same border line 0 or size.
  static bool on_border(double a, double b, int size) {
    constexpr double step = 1.0 / 256;
    for (const double line : {0.0, static_cast<double>(size)})
      if (std::abs(a - line) <= step && std::abs(b - line) <= step) return true;
    return false;
  }

  static void mark_near_segment(double ax, double ay, double bx, double by, int width, int height,
                                std::vector<std::uint8_t>& edge) {
    const int x0 = std::max(0, int(std::floor(std::min(ax, bx))) - 1);
    const int x1 = std::min(width - 1, int(std::floor(std::max(ax, bx))) + 1);
    const int y0 = std::max(0, int(std::floor(std::min(ay, by))) - 1);
    const int y1 = std::min(height - 1, int(std::floor(std::max(ay, by))) + 1);
    for (int y = y0; y <= y1; ++y) mark_in_row(ax, ay, bx, by, y, x0, x1, width, edge);
  }

  // Pixel centres of row y, x0 <= x <= x1, within `radius` pixels of the segment.
  static void mark_in_row(double ax, double ay, double bx, double by, int y, int x0, int x1,
                          int width, std::vector<std::uint8_t>& edge, double radius = 1) {
    const double dx = bx - ax, dy = by - ay;
    const double length2 = dx * dx + dy * dy;
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5 - ax, py = y + 0.5 - ay;
      const double t = length2 > 0 ? std::clamp((px * dx + py * dy) / length2, 0.0, 1.0) : 0.0;
      const double ex = px - t * dx, ey = py - t * dy;
      if (ex * ex + ey * ey <= radius * radius) edge[static_cast<std::size_t>(y) * width + x] = 1;
    }
  }

  // mark_near_segment, testing in each row only the centres whose x lies within two pixels of
  // the segment's x over the part of it less than one pixel away in y: a centre within one pixel
  // of the segment is within one pixel in x of its nearest point, whose y is within one pixel
  // of the row's. The extra pixel of margin covers the rounding of the test.
  static void mark_near_segment_by_rows(double ax, double ay, double bx, double by, int width,
                                        int height, std::vector<std::uint8_t>& edge,
                                        double radius = 1) {
    const int x0 = std::max(0, int(std::floor(std::min(ax, bx))) - 1);
    const int x1 = std::min(width - 1, int(std::floor(std::max(ax, bx))) + 1);
    const int y0 = std::max(0, int(std::floor(std::min(ay, by))) - 1);
    const int y1 = std::min(height - 1, int(std::floor(std::max(ay, by))) + 1);
    const double dx = bx - ax, dy = by - ay;
    for (int y = y0; y <= y1; ++y) {
      double t_low = 0, t_high = 1;
      if (dy != 0) {
        const double t1 = (y + 0.5 - radius - ay) / dy, t2 = (y + 0.5 + radius - ay) / dy;
        t_low = std::clamp(std::min(t1, t2), 0.0, 1.0);
        t_high = std::clamp(std::max(t1, t2), 0.0, 1.0);
      }
      const double xa = ax + t_low * dx, xb = ax + t_high * dx;
      const double from = std::floor(std::min(xa, xb) - 2.5),
                   to = std::ceil(std::max(xa, xb) + 1.5);
      if (!(from <= to)) {  // not finite: every pixel of the box, as mark_near_segment does
        mark_in_row(ax, ay, bx, by, y, x0, x1, width, edge, radius);
        continue;
      }
      const int first = int(std::max(from, double(x0))), last = int(std::min(to, double(x1)));
      mark_in_row(ax, ay, bx, by, y, first, last, width, edge, radius);
    }
  }

  bool flat_;
  std::map<Key, Use> uses_;
};

}  // namespace glc
