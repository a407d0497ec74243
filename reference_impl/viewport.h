// Perspective division and the viewport transformation (OpenGL 2.1 spec 2.11, 2.11.1): clip
// coordinates to normalized device coordinates to window coordinates. The viewport is the whole
// framebuffer (Scene has no glViewport); the depth range is glDepthRange's.
#pragma once

#include <array>

#include "reference_impl/clipping.h"

namespace glc {

struct Viewport {
  int width = 0;
  int height = 0;
  double depth_near = 0.0;  // glDepthRange n
  double depth_far = 1.0;   // glDepthRange f
};

template <typename Real>
struct WindowVertex {
  Real x = 0, y = 0;  // window coordinates, pixel (i, j) has its centre at (i + 1/2, j + 1/2)
  Real z = 0;         // window depth in [n, f]
  Real inv_w = 1;     // 1 / w_c, the weight of perspective-correct interpolation (spec 3.5.1)
  std::array<Real, kMaxVaryings> varyings{};
  bool undefined = false;
};

// x_w = (p_x / 2) x_d + o_x, y_w likewise, z_w = ((f - n) / 2) z_d + (n + f) / 2, with
// x_d = x_c / w_c (spec 2.11, 2.11.1; o_x = p_x / 2 for a viewport at the origin).
template <typename Real>
WindowVertex<Real> to_window(const ClipVertex<Real>& v, const Viewport& viewport);

}  // namespace glc
