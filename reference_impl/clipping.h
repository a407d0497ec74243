// Clipping in homogeneous clip coordinates (OpenGL 2.1 spec 2.12): a polygon is clipped against
// the six planes of the view volume -w_c <= x_c, y_c, z_c <= w_c; a vertex made by clipping
// interpolates the clip position and every attribute with the same t (spec 2.12 and 2.14.8:
// P = t P1 + (1 - t) P2, c = t c1 + (1 - t) c2).
//
// Measured against Mesa 22.3 llvmpipe: a triangle reaching outside the viewport in x or y is
// clipped there too (no guard band): with the x/y planes pushed out to 32 w_c, 5 of 600 random
// triangles covered a pixel llvmpipe does not; clipped at w_c, none. The new vertices move the
// edges by the rounding of the intersection, which is why the plane order and the arithmetic
// below follow the draw module's (src/gallium/auxiliary/draw/draw_pipe_clip.c).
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

// Sutherland-Hodgman clipping of a convex polygon against x_c <= w_c, x_c >= -w_c, y_c <= w_c,
// y_c >= -w_c, z_c >= -w_c, z_c <= w_c in that order; returns the visible part (possibly empty).
// A new vertex is computed from whichever endpoint of its edge is nearer the plane, so two
// polygons sharing an edge get bit-identical new vertices there.
template <typename Real>
std::vector<ClipVertex<Real>> clip_polygon(const std::vector<ClipVertex<Real>>& polygon);

}  // namespace glc
