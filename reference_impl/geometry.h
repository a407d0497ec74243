// Points, vectors and normals as distinct types, so that each is transformed the way OpenGL 2.1
// transforms it: points by the full 4x4 matrix (spec 2.11), directions by its upper 3x3 (spec
// 2.14.1, spot direction), normals by the inverse transpose of the upper 3x3 (spec 2.11.3).
// A normal cannot be multiplied by a point's matrix because no such overload exists.
#pragma once

#include <cmath>
#include <limits>

#include <glm/glm.hpp>

namespace glc {

template <typename Real>
using RVec3 = glm::vec<3, Real, glm::defaultp>;
template <typename Real>
using RVec4 = glm::vec<4, Real, glm::defaultp>;
template <typename Real>
using RMat3 = glm::mat<3, 3, Real, glm::defaultp>;
template <typename Real>
using RMat4 = glm::mat<4, 4, Real, glm::defaultp>;

// A homogeneous point (x, y, z, w); w = 0 is a point at infinity (a direction), as GL allows
// for light positions.
template <typename Real>
struct Point {
  RVec4<Real> h;
};

// A surface normal: transformed by the inverse transpose of the upper 3x3.
template <typename Real>
struct Normal {
  RVec3<Real> n;
};

// The normal matrix of spec 2.11.3: n' = n M^-1 for the row vector n, that is
// n' = (M^-1)^T n for a column vector, M the upper-left 3x3 of the modelview. Computed as the
// cofactor matrix over the determinant (columns c1 x c2, c2 x c0, c0 x c1 of M), which also
// gives a usable direction when M is singular and the inverse does not exist.
template <typename Real>
struct NormalMatrix {
  RMat3<Real> inverse_transpose{Real(1)};
  bool singular = false;  // M has no inverse: the spec's n M^-1 is undefined

  explicit NormalMatrix(const RMat3<Real>& m) {
    const RMat3<Real> cofactor(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]),
                               glm::cross(m[0], m[1]));
    const Real det = glm::dot(m[0], cofactor[0]);
    singular = det == Real(0) || !std::isfinite(det);
    inverse_transpose = singular ? cofactor : cofactor * (Real(1) / det);
  }
  NormalMatrix() = default;

  Normal<Real> operator()(const Normal<Real>& n) const { return {inverse_transpose * n.n}; }
};

// A transform that knows how to apply itself to each kind of geometric object; named by the
// spaces it maps (eye_from_object, clip_from_eye).
template <typename Real>
struct Transform {
  RMat4<Real> m{Real(1)};
  NormalMatrix<Real> normal_matrix;

  Transform() = default;
  explicit Transform(const RMat4<Real>& matrix) : m(matrix), normal_matrix(RMat3<Real>(matrix)) {}

  Point<Real> operator()(const Point<Real>& p) const { return {m * p.h}; }
  Normal<Real> operator()(const Normal<Real>& n) const { return normal_matrix(n); }
};

// The spec's vector P1P2 between two homogeneous points (spec 2.14.1, "we denote by P1P2 the
// vector from P1 to P2"), as a unit direction and the distance ||P1P2|| used by attenuation.
template <typename Real>
struct Direction {
  RVec3<Real> unit{Real(0)};
  Real distance = Real(0);
  bool defined = true;  // false: both points at infinity, or the points coincide
};

// The unit vector along d and, when both points are finite, its length. A zero or non-finite
// d has no direction; the defined value chosen here is the zero vector, which makes every dot
// product with it 0.
template <typename Real>
Direction<Real> unit_direction(const RVec3<Real>& d, bool both_finite) {
  Direction<Real> result;
  const Real length = glm::length(d);
  if (!(length > Real(0)) || !std::isfinite(length)) {
    result.defined = false;
    return result;
  }
  result.unit = d / length;
  // A point at infinity is infinitely far from a finite one.
  result.distance = both_finite ? length : std::numeric_limits<Real>::infinity();
  return result;
}

// P1P2 for two finite points given by (x, y, z) with w already divided out.
template <typename Real>
Direction<Real> direction_between(const RVec3<Real>& p1, const RVec3<Real>& p2) {
  return unit_direction(p2 - p1, true);
}

// Spec 2.14.1: if P2 has w = 0 and P1 does not, P1P2 is the unit vector along P2's (x, y, z);
// if P1 has w = 0 and P2 does not, it is the negative of the unit vector along P1's (x, y, z);
// both w = 0 is undefined, and so is the direction between coincident points.
template <typename Real>
Direction<Real> direction_between(const Point<Real>& p1, const Point<Real>& p2) {
  const bool p1_finite = p1.h.w != Real(0);
  const bool p2_finite = p2.h.w != Real(0);
  if (p1_finite && p2_finite)
    return direction_between(RVec3<Real>(p1.h) / p1.h.w, RVec3<Real>(p2.h) / p2.h.w);
  if (p1_finite) return unit_direction(RVec3<Real>(p2.h), false);
  if (p2_finite) return unit_direction(-RVec3<Real>(p1.h), false);
  Direction<Real> undefined;
  undefined.defined = false;
  return undefined;
}

}  // namespace glc
