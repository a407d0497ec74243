// The lighting equation of OpenGL 2.1 (spec 2.14.1, 2.14.2, 2.14.3, 2.14.6) as per-draw data plus
// one evaluation function chosen per draw from the draw's features, in the spirit of Mesa's
// ffvertex_prog.c state key: only enabled lights are in the loop, spot and attenuation terms run
// only for the lights that have them, and two-sided lighting, the local viewer, separate
// specular and the reflection specular model are compile-time choices of the evaluator.
//
// Symbols follow the spec: V the vertex, n its normal, P_pli the light position, VP_pli the unit
// vector from V to it, h_i the half vector, att_i attenuation, spot_i the spotlight factor, f_i
// the specular switch; materials a_cm, d_cm, s_cm, e_cm, s_rm; light colours a_cli, d_cli, s_cli;
// the light model's ambient a_cs.
//
// Where the spec leaves a value undefined, the value chosen is defined here and the result is
// flagged (LitColors::undefined) so that a comparer can exclude it; no NaN reaches a colour:
// - VP_pli for a positional light exactly at the vertex (spec 2.14.1 gives P1P2 no value for
//   coincident points): the zero vector, so n . VP_pli = 0 and the light adds only ambient.
// - the half vector h_i = 0 (VP_pli = -VP_e): n . h_i is taken as 0.
// - 0^0 in (n . h_i)^s_rm with s_rm = 0 (and in spot_i with spot exponent 0): 1, as C's pow.
// - att_i with a zero denominator (all three factors 0, or only k0 = 0 at distance 0): 1.
// - a zero spot direction: P_pli V . s_dli is taken as 0.
// - a zero-length normal under GL_NORMALIZE, or a singular modelview (vertex_stage.h).
// - (n . h_i)^s_rm beyond 2^32, the largest magnitude spec 2.1.1 guarantees (a long normal
//   without GL_NORMALIZE): even times a zero specular colour, whose product is 0 in exact
//   arithmetic, a float GL overflows to infinity and gets NaN (beyond_guaranteed_range); also
//   for a light with att_i spot_i = 0, which a GL multiplies after the power.
// - f_i where n . VP_pli is within 1e-5 |n| of 0, and spot_i where P_pli V . s_dli is within 1e-5
//   of cos(c_rli) but not equal to it (spec 2.1.1 asks results accurate to about 1 part in 10^5,
//   so a GL may take either side of the jump; spot_edge_uncertain).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "reference_impl/deliberate_mistakes.h"
#include "reference_impl/geometry.h"
#include "reference_impl/modelled_deviations.h"
#include "reference_impl/shading_interface.h"
#include "reference_impl/vertex_stage.h"
#include "scene/scene.h"

namespace glc {

// One enabled light, in eye coordinates, with what the equation needs precomputed per draw.
template <typename Real>
struct LightSource {
  RVec3<Real> a_cli{Real(0)}, d_cli{Real(0)}, s_cli{Real(0)};
  Point<Real> P_pli{RVec4<Real>(0, 0, 1, 0)};
  bool positional = false;  // P_pli's w != 0: VP_pli, att_i and spot's P_pli V vary per vertex
  RVec3<Real> P_pli_xyz{Real(0)};  // positional: (x, y, z) / w, divided once per draw
  // Directional light: VP_pli is constant (spec 2.14.1, the P1P2 rule for w = 0).
  RVec3<Real> VP_directional{Real(0), Real(0), Real(1)};
  bool attenuated = false;  // (k0, k1, k2) != (1, 0, 0) and positional
  Real k0 = Real(1), k1 = Real(0), k2 = Real(0);
  bool spot = false;                              // spot_cutoff != 180
  RVec3<Real> s_dli{Real(0), Real(0), Real(-1)};  // unit spot direction, eye coordinates
  Real s_rli = Real(0);                           // spot exponent
  Real cos_c_rli = Real(-1);                      // cos(spot cutoff)
  bool spot_direction_zero = false;
  // For a directional light att_i * spot_i is the same at every vertex; computed once.
  Real directional_att_spot = Real(1);
  bool directional_undefined = false;
};

// A material as the equation reads it (spec 2.14.1, table 2.9): colours without the light.
template <typename Real>
struct MaterialTerms {
  RVec4<Real> a_cm, d_cm, s_cm, e_cm;
  Real s_rm = Real(0);
};

template <typename Real>
struct LightingSetup;

template <typename Real>
using LightingFunction = LitColors<Real> (*)(const LightingSetup<Real>&, const RVec4<Real>& V,
                                             const RVec3<Real>& n, const RVec4<Real>& color);

template <typename Real>
struct LightingSetup {
  std::array<LightSource<Real>, kMaxLights> lights{};  // the enabled ones, in index order
  int light_count = 0;
  MaterialTerms<Real> front, back;
  RVec4<Real> a_cs{Real(0)};
  bool color_material = false;
  ColorMaterial color_material_state;
  LightingFunction<Real> evaluate = nullptr;  // chosen from the features
  DeliberateMistakes mistakes{};              // none by default: GL's equation
  ModelledDeviations deviations{};            // none by default: GL's equation
};

template <typename Real>
struct DrawSetup {
  Features features;
  VertexTransform<Real> vertex;
  LightingSetup<Real> lighting;
};

// spot_i of spec 2.14.1 for a given P_pli V . s_dli (before clamping):
//   (P_pli V . s_dli)^s_rli when that is >= cos(c_rli) (inside includes the edge), else 0;
//   1 when the cutoff is 180 (the caller does not call this then).
template <typename Real>
Real spot_factor(Real PV_dot_s, Real cos_c_rli, Real s_rli, bool& undefined);

// Spec 2.1.1 guarantees floating-point magnitudes up to 2^32 only (2^10 for colours): a factor
// of the lighting equation beyond that, such as (n . h_i)^s_rm with a long normal, has no value
// every GL must compute (float overflows to infinity near 2^128, and infinity times a zero colour
// is NaN), so the result is flagged undefined.
template <typename Real>
bool beyond_guaranteed_range(Real factor) {
  return !(factor <= Real(4294967296.0));
}

// Whether adding or leaving out factor * s_cm_s_cli can change an 8-bit colour.
template <typename Real>
bool visible_jump(Real factor, const RVec3<Real>& s_cm_s_cli) {
  const Real largest =
      std::max({std::abs(s_cm_s_cli.r), std::abs(s_cm_s_cli.g), std::abs(s_cm_s_cli.b)});
  return std::abs(factor) * largest > Real(0.5 / 255);
}

// Whether a spot factor's cone test is within rounding of its edge: P_pli V . s_dli within
// 1e-5 of cos(c_rli), the accuracy spec 2.1.1 asks, so that a GL may put the vertex on either
// side and spot_i jumps between 0 and cos(c_rli)^s_rli. Exactly on the edge the spec's >= decides
// only where every float GL meets the same tie: each component of PV and s_dli a float, and
// their dot in float equal to cos(c_rli) (extremes/spot_cutoff_0_on_axis: axis-aligned unit
// vectors, exact in any binary arithmetic). A rotation of the light or the vertex leaves a tie
// in double that float rounds either way, however the reference rounds it: seed 2026 found
// llvmpipe lighting such a vertex and softpipe not, and glsl-gouraud darkening one whose
// components, rounded to float, still met the tie.
template <typename Real>
bool spot_edge_uncertain(Real PV_dot_s, Real cos_c_rli, const RVec3<Real>& PV,
                         const RVec3<Real>& s_dli) {
  if (!(std::abs(PV_dot_s - cos_c_rli) <= Real(1e-5))) return false;
  if (PV_dot_s != cos_c_rli) return true;
  for (int i = 0; i < 3; ++i)
    if (static_cast<Real>(static_cast<float>(PV[i])) != PV[i] ||
        static_cast<Real>(static_cast<float>(s_dli[i])) != s_dli[i])
      return true;
  const float in_float = static_cast<float>(PV.x) * static_cast<float>(s_dli.x) +
                         static_cast<float>(PV.y) * static_cast<float>(s_dli.y) +
                         static_cast<float>(PV.z) * static_cast<float>(s_dli.z);
  return in_float != static_cast<float>(cos_c_rli);
}

// spot_factor, or 0 on the cone's edge under the modelled strict_spot_cone deviation.
template <typename Real>
Real spot_factor_as(const ModelledDeviations& d, Real PV_dot_s, Real cos_c_rli, Real s_rli,
                    bool& undefined) {
  if (d.strict_spot_cone && !(PV_dot_s > cos_c_rli)) return Real(0);
  return spot_factor(PV_dot_s, cos_c_rli, s_rli, undefined);
}

// att_i of spec 2.14.1 for a positional light at distance ||VP_pli||.
template <typename Real>
Real attenuation_factor(Real distance, Real k0, Real k1, Real k2, bool& undefined);

// cos of an angle in degrees, exact at 0 and 90, where the spot test compares with equality.
double cos_degrees(double degrees);

}  // namespace glc
