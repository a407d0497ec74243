#include "reference_impl/clipping.h"

#include <cmath>
#include <tuple>

namespace glc {

namespace {

// A clip plane as the signed distance d(P) = sign * P[axis] + w_c; inside when d >= 0.
struct Plane {
  int axis;
  double sign;
};

constexpr std::array<Plane, 6> kPlanes = {{{0, -1}, {0, 1}, {1, -1}, {1, 1}, {2, 1}, {2, -1}}};

template <typename Real>
Real distance(const Plane& p, const RVec4<Real>& v) {
  return static_cast<Real>(p.sign) * v[p.axis] + v.w;
}

// Lexicographic order of clip positions, to break a tie between equally near endpoints.
template <typename Real>
bool before(const RVec4<Real>& a, const RVec4<Real>& b) {
  return std::tie(a.x, a.y, a.z, a.w) < std::tie(b.x, b.y, b.z, b.w);
}

// The point where edge (a, b) meets the plane (spec 2.12, 2.14.8), stepping from the endpoint
// nearer the plane: P = a + t (b - a) with t = d_a / (d_a - d_b), attributes with the same t.
template <typename Real>
ClipVertex<Real> intersect(const Plane& plane, const ClipVertex<Real>& a,
                           const ClipVertex<Real>& b) {
  const Real da = distance(plane, a.position);
  const Real db = distance(plane, b.position);
  const bool b_nearer = std::abs(db) < std::abs(da) ||
                        (std::abs(db) == std::abs(da) && before(b.position, a.position));
  if (b_nearer) return intersect(plane, b, a);
  const Real t = da / (da - db);
  ClipVertex<Real> out;
  out.position = a.position + t * (b.position - a.position);
  for (int i = 0; i < kMaxVaryings; ++i)
    out.varyings[i] = a.varyings[i] + t * (b.varyings[i] - a.varyings[i]);
  out.undefined = a.undefined || b.undefined;
  return out;
}

template <typename Real>
std::vector<ClipVertex<Real>> clip_against(const Plane& plane,
                                           const std::vector<ClipVertex<Real>>& in) {
  std::vector<ClipVertex<Real>> out;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const ClipVertex<Real>& cur = in[i];
    const ClipVertex<Real>& next = in[(i + 1) % in.size()];
    const bool cur_in = distance(plane, cur.position) >= 0;
    const bool next_in = distance(plane, next.position) >= 0;
    if (cur_in) out.push_back(cur);
    if (cur_in != next_in) out.push_back(intersect(plane, cur, next));
  }
  return out;
}

}  // namespace

template <typename Real>
std::vector<ClipVertex<Real>> clip_polygon(const std::vector<ClipVertex<Real>>& polygon) {
  std::vector<ClipVertex<Real>> result = polygon;
  for (const Plane& plane : kPlanes) {
    if (result.size() < 3) return {};
    result = clip_against(plane, result);
  }
  if (result.size() < 3) return {};
  // Inside every plane means |z_c| <= w_c, so w_c >= 0; w_c = 0 leaves only the point
  // (0, 0, 0, 0), whose window position is undefined: such a polygon has no area to draw.
  for (const ClipVertex<Real>& v : result)
    if (!(v.position.w > 0)) return {};
  return result;
}

template std::vector<ClipVertex<double>> clip_polygon(const std::vector<ClipVertex<double>>&);
template std::vector<ClipVertex<float>> clip_polygon(const std::vector<ClipVertex<float>>&);

}  // namespace glc
