// The scalar factors of the lighting equation (spec 2.14.1), kept apart so they can be tested
// on their own with hand-derived numbers.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "reference_impl/lighting.h"

namespace glc {

// The spot test of spec 2.14.1 compares with cos(c_rli) using >=; at the cutoffs 0 and 90 the
// exact cosines 1 and 0 are used, so that a vertex exactly on the cone's edge (a dot product of
// exactly 1 or 0) is inside, as the spec says, rather than lost to the rounding of pi / 2.
double cos_degrees(double degrees) {
  if (degrees == 0.0) return 1.0;
  if (degrees == 90.0) return 0.0;
  if (degrees == 180.0) return -1.0;
  return std::cos(degrees * std::numbers::pi / 180.0);
}

// Spec 2.14.1: spot_i = (P_pli V (.) s_dli)^s_rli if P_pli V . s_dli >= cos(c_rli), else 0, where
// (.) clamps the dot product at 0. 0^0 (a cutoff of 90 or more, the vertex at 90 degrees, spot
// exponent 0) is undefined in the spec; 1 is chosen, as C's pow gives.
template <typename Real>
Real spot_factor(Real PV_dot_s, Real cos_c_rli, Real s_rli, bool& undefined) {
  if (!(PV_dot_s >= cos_c_rli)) return Real(0);
  const Real base = std::max(PV_dot_s, Real(0));
  if (base == Real(0) && s_rli == Real(0)) {
    undefined = true;
    return Real(1);
  }
  return std::pow(base, s_rli);
}

// Spec 2.14.1: att_i = 1 / (k0 + k1 ||VP_pli|| + k2 ||VP_pli||^2) for a positional light. A term
// whose factor is 0 is left out rather than multiplied, so an infinite distance (a vertex at
// infinity) cannot make 0 * inf = NaN. A zero denominator is undefined; 1 is chosen.
template <typename Real>
Real attenuation_factor(Real distance, Real k0, Real k1, Real k2, bool& undefined) {
  Real denominator = k0;
  if (k1 != Real(0)) denominator += k1 * distance;
  if (k2 != Real(0)) denominator += k2 * distance * distance;
  if (denominator == Real(0)) {
    undefined = true;
    return Real(1);
  }
  return Real(1) / denominator;
}

template float spot_factor<float>(float, float, float, bool&);
template double spot_factor<double>(double, double, double, bool&);
template float attenuation_factor<float>(float, float, float, float, bool&);
template double attenuation_factor<double>(double, double, double, double, bool&);

}  // namespace glc
