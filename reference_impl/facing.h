// Facing and culling (OpenGL 2.1 spec 2.14.1 eq. 2.6, 3.5.1): a polygon's facing comes
// from the signed area of its window-space vertices and glFrontFace; glCullFace discards front,
// back or both.
#pragma once

#include <vector>

#include "reference_impl/viewport.h"
#include "scene/state.h"

namespace glc {

// a = 1/2 sum_i (x_i y_{i+1} - x_{i+1} y_i) over the polygon's window vertices (spec eq. 2.6);
// positive when the vertices run counter-clockwise in GL's y-up window frame.
template <typename Real>
Real signed_area(const std::vector<WindowVertex<Real>>& polygon);

// Whether a is within the rounding of a GL that computes it in float from the same window
// positions: |2a| <= 2^-20 sum_i (|x_i y_{i+1}| + |x_{i+1} y_i|), a few float ulps of the terms
// it cancels. An edge-on polygon's sign is then a coin flip (measured: a torus seen edge-on under
// glCullFace(GL_FRONT) kept a sliver in the reference that softpipe culled).
template <typename Real>
bool area_within_rounding(const std::vector<WindowVertex<Real>>& polygon);

// CCW: front when a > 0; CW: front when a < 0 (spec 2.14.1). A zero-area polygon covers no
// pixel, so its facing never shows; it counts as back-facing.
bool is_front_facing(double signed_area, FrontFace front_face);

// Whether glCullFace with culling enabled discards a polygon of this facing (spec 3.5.1).
bool is_culled(bool front_facing, const Enables& enable, Face cull_face);

}  // namespace glc
