#include "reference_impl/fragment.h"

namespace glc {

template <typename Real>
std::array<Real, 3> barycentric(const std::array<const WindowVertex<Real>*, 3>& v, Real x, Real y) {
  // Twice the signed area of the triangle (p, q, r).
  auto area = [](Real px, Real py, Real qx, Real qy, Real rx, Real ry) {
    return (qx - px) * (ry - py) - (qy - py) * (rx - px);
  };
  const WindowVertex<Real>& a = *v[0];
  const WindowVertex<Real>& b = *v[1];
  const WindowVertex<Real>& c = *v[2];
  const Real whole = area(a.x, a.y, b.x, b.y, c.x, c.y);
  const Real la = area(x, y, b.x, b.y, c.x, c.y) / whole;
  const Real lb = area(a.x, a.y, x, y, c.x, c.y) / whole;
  return {la, lb, Real(1) - la - lb};
}

template <typename Real>
std::array<Real, 3> perspective_weights(const std::array<const WindowVertex<Real>*, 3>& v,
                                        const std::array<Real, 3>& abc) {
  const std::array<Real, 3> q = {abc[0] * v[0]->inv_w, abc[1] * v[1]->inv_w, abc[2] * v[2]->inv_w};
  const Real sum = q[0] + q[1] + q[2];
  return {q[0] / sum, q[1] / sum, q[2] / sum};
}

template <typename Real>
Real interpolate_depth(const std::array<const WindowVertex<Real>*, 3>& v,
                       const std::array<Real, 3>& abc) {
  return abc[0] * v[0]->z + abc[1] * v[1]->z + abc[2] * v[2]->z;
}

template std::array<double, 3> barycentric(const std::array<const WindowVertex<double>*, 3>&,
                                           double, double);
template std::array<float, 3> barycentric(const std::array<const WindowVertex<float>*, 3>&, float,
                                          float);
template std::array<double, 3> perspective_weights(
    const std::array<const WindowVertex<double>*, 3>&, const std::array<double, 3>&);
template std::array<float, 3> perspective_weights(const std::array<const WindowVertex<float>*, 3>&,
                                                  const std::array<float, 3>&);
template double interpolate_depth(const std::array<const WindowVertex<double>*, 3>&,
                                  const std::array<double, 3>&);
template float interpolate_depth(const std::array<const WindowVertex<float>*, 3>&,
                                 const std::array<float, 3>&);

}  // namespace glc
