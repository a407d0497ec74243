#include "reference_impl/viewport.h"

namespace glc {

template <typename Real>
WindowVertex<Real> to_window(const ClipVertex<Real>& v, const Viewport& viewport) {
  const Real inv_w = Real(1) / v.position.w;
  const Real half_width = static_cast<Real>(viewport.width) / 2;
  const Real half_height = static_cast<Real>(viewport.height) / 2;
  const Real n = static_cast<Real>(viewport.depth_near);
  const Real f = static_cast<Real>(viewport.depth_far);
  WindowVertex<Real> w;
  w.x = half_width * (v.position.x * inv_w) + half_width;
  w.y = half_height * (v.position.y * inv_w) + half_height;
  w.z = (f - n) / 2 * (v.position.z * inv_w) + (n + f) / 2;
  w.inv_w = inv_w;
  w.varyings = v.varyings;
  w.undefined = v.undefined;
  return w;
}

template WindowVertex<double> to_window(const ClipVertex<double>&, const Viewport&);
template WindowVertex<float> to_window(const ClipVertex<float>&, const Viewport&);

}  // namespace glc
