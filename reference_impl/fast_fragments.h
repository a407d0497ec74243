// The fast path of the per-fragment stages (docs/fast-reference.md). render.cpp's
// straightforward path visits a triangle's pixels one at a time (rasterize_triangle) and runs
// fragment() on each: barycentric coordinates, the depth test, interpolation, shading, the write.
// This runs the same operations, in the same order for every pixel, on rows of coverage and
// blocks of fragments (lanes.h): each row's edge functions with the row's terms hoisted, the
// depth test on the block, then interpolation and shading only for the fragments that passed,
// with the lighting of Phong shading specialised on the draw's features (fast_lighting.h).
// Fragments of one triangle cover distinct pixels, and triangles are finished in draw order, so
// every pixel sees the same sequence of depth tests and writes as on the straightforward path.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "reference_impl/fast_lighting.h"
#include "reference_impl/lanes.h"
#include "reference_impl/rasterizer.h"
#include "reference_impl/render_target.h"
#include "reference_impl/viewport.h"

namespace glc {

// What every fragment of one draw shares (render.cpp's DrawRenderer flags).
template <typename Real>
struct FastDraw {
  bool flat = false;   // flat shading: the polygon's colour (spec 2.14.7)
  bool phong = false;  // lighting per fragment
  bool depth_test = false;
  CoverageProfile::DepthRounding depth_rounding = CoverageProfile::DepthRounding::nearest_even;
  const DrawSetup<Real>* setup = nullptr;         // phong: the lighting equation's per-draw data
  bool unnormalized_interpolated_normal = false;  // the deliberate mistake of that name
  // phong under shade_model flat: the current colour is the polygon's (FastTriangle), not
  // interpolated (spec 2.14.7; render.cpp's DrawRenderer::flat_current_color_).
  bool flat_current_color = false;
};

// One triangle of a clipped polygon and what the polygon gives all its fragments.
template <typename Real>
struct FastTriangle {
  std::array<const WindowVertex<Real>*, 3> vertices{};
  bool back_colors = false;  // two-sided lighting on a back-facing polygon (spec 2.14.1)
  RVec4<Real> flat_color{Real(0)};
  bool flat_undefined = false;
  RVec4<Real> current_color{Real(0)};  // FastDraw::flat_current_color: the provoking vertex's
};

template <typename Real>
class FastFragments {
 public:
  FastFragments(const FastDraw<Real>& draw, RenderTarget<Real>& target);

  // Everything render.cpp's fragment() does for each pixel rasterize_triangle visits.
  void draw(const FastTriangle<Real>& triangle, const TriangleCoverage& coverage);

 private:
  struct Block {
    int count = 0;
    std::array<int, kLanes> x{}, y{};
  };
  void flush(const FastTriangle<Real>& triangle);
  void write(std::size_t at, Real r, Real g, Real b, Real a, bool undefined);
  void shade_gouraud(const FastTriangle<Real>& t, const std::array<Lanes<Real>, 3>& k, int count,
                     const std::array<std::size_t, kLanes>& at);
  void shade_phong(const FastTriangle<Real>& t, const std::array<Lanes<Real>, 3>& k, int count,
                   const std::array<std::size_t, kLanes>& at);

  FastDraw<Real> draw_;
  RenderTarget<Real>& target_;
  BlockLighting<Real> lighting_ = nullptr;
  std::vector<std::uint8_t> row_;  // one row's coverage
  Block block_;
  PhongLanes<Real> phong_lanes_;
  std::array<std::uint8_t, kLanes> kept_tie_{};  // of the kept fragments: a depth tie
};

}  // namespace glc
