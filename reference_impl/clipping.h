// Clipping in homogeneous clip coordinates (OpenGL 2.1 spec 2.12): a polygon is clipped against
// the view volume -w_c <= x_c, y_c, z_c <= w_c; a vertex made by clipping interpolates the
// clip position and every attribute with the same t (spec 2.12 and 2.14.8: P = t P1 +
// (1 - t) P2, c = t c1 + (1 - t) c2).
//
// The x and y planes are pushed out to a guard band (what llvmpipe's draw module does): the part
// of a polygon between the view volume's x/y planes and the guard band lies outside the
// viewport and is removed by the rasterizer's viewport-bounded scan, which gives the same
// pixels without moving any edge by the rounding of a clipped vertex. The guard band only
// keeps window coordinates small enough for exact fixed-point edge functions.
#pragma once

#include <array>
#include <vector>

#include "reference_impl/shading_interface.h"

namespace glc {

// Attributes carried through clipping and interpolated across a triangle: four RGBA colours for
// per-vertex shading, or eye position, normal and current colour for Phong.
inline constexpr int kMaxVaryings = 16;

template <typename Real>
struct ClipVertex {
  RVec4<Real> position;  // clip coordinates
  std::array<Real, kMaxVaryings> varyings{};
  bool undefined = false;  // some attribute the spec leaves undefined
};

// |x_c| and |y_c| may reach kGuardBand * w_c before a polygon is clipped in x or y.
inline constexpr double kGuardBand = 32.0;

// Sutherland-Hodgman clipping of a convex polygon; returns the visible part (possibly empty).
// A new vertex on an edge is computed from the edge's endpoints in a fixed order, so two
// polygons sharing an edge get bit-identical new vertices there.
template <typename Real>
std::vector<ClipVertex<Real>> clip_polygon(const std::vector<ClipVertex<Real>>& polygon);

}  // namespace glc
