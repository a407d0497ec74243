#include "reference_impl/facing.h"

#include <cmath>

namespace glc {

template <typename Real>
Real signed_area(const std::vector<WindowVertex<Real>>& polygon) {
  Real twice_area = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const WindowVertex<Real>& a = polygon[i];
    const WindowVertex<Real>& b = polygon[(i + 1) % polygon.size()];
    twice_area += a.x * b.y - b.x * a.y;
  }
  return twice_area / 2;
}

template double signed_area(const std::vector<WindowVertex<double>>&);
template float signed_area(const std::vector<WindowVertex<float>>&);

template <typename Real>
bool area_within_rounding(const std::vector<WindowVertex<Real>>& polygon) {
  double twice_area = 0, terms = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const WindowVertex<Real>& a = polygon[i];
    const WindowVertex<Real>& b = polygon[(i + 1) % polygon.size()];
    const double ab = static_cast<double>(a.x) * static_cast<double>(b.y);
    const double ba = static_cast<double>(b.x) * static_cast<double>(a.y);
    twice_area += ab - ba;
    terms += std::abs(ab) + std::abs(ba);
  }
  return std::abs(twice_area) <= std::ldexp(terms, -20);
}

template bool area_within_rounding(const std::vector<WindowVertex<double>>&);
template bool area_within_rounding(const std::vector<WindowVertex<float>>&);

bool is_front_facing(double signed_area, FrontFace front_face) {
  return front_face == FrontFace::ccw ? signed_area > 0 : signed_area < 0;
}

bool is_culled(bool front_facing, const Enables& enable, Face cull_face) {
  if (!enable.cull_face) return false;
  switch (cull_face) {
    case Face::front:
      return front_facing;
    case Face::back:
      return !front_facing;
    case Face::front_and_back:
      return true;
  }
  return false;
}

}  // namespace glc
