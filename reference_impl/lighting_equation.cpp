// The lighting equation of spec 2.14.1, per vertex (or per fragment for Phong shading):
//   c = e_cm + a_cm * a_cs
//       + sum_i att_i spot_i [a_cm * a_cli + (n (.) VP_pli) d_cm * d_cli
//                             + f_i (n (.) h_i)^s_rm s_cm * s_cli]
// with (.) the dot product clamped at 0. Compile-time flags remove the terms a draw does not use.
#include "reference_impl/lighting_equation.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace glc {
namespace {

template <typename Real>
RVec3<Real> rgb(const RVec4<Real>& c) {
  return RVec3<Real>(c);
}

template <typename Real>
Real clamped_dot(const RVec3<Real>& a, const RVec3<Real>& b) {
  return std::max(glm::dot(a, b), Real(0));
}

// Spec 2.14.3: with GL_COLOR_MATERIAL the current colour replaces the material properties the
// mode names, for the faces the face names. Returns m itself when nothing is replaced, else the
// replaced copy written to scratch, so that the common case copies nothing.
template <typename Real>
const MaterialTerms<Real>& material_at_vertex(const LightingSetup<Real>& s,
                                              const MaterialTerms<Real>& m, Face face,
                                              const RVec4<Real>& color,
                                              MaterialTerms<Real>& scratch) {
  const Face tracked = s.color_material_state.face;
  if (!s.color_material || (tracked != Face::front_and_back && tracked != face)) return m;
  scratch = m;
  switch (s.color_material_state.mode) {
    case ColorMaterialMode::emission:
      scratch.e_cm = color;
      break;
    case ColorMaterialMode::ambient:
      scratch.a_cm = color;
      break;
    case ColorMaterialMode::diffuse:
      scratch.d_cm = color;
      break;
    case ColorMaterialMode::specular:
      scratch.s_cm = color;
      break;
    case ColorMaterialMode::ambient_and_diffuse:
      scratch.a_cm = scratch.d_cm = color;
      break;
  }
  return scratch;
}

// The vertex V as a homogeneous point and, when finite, with w divided out once.
template <typename Real>
struct VertexPoint {
  Point<Real> V;
  bool finite;
  RVec3<Real> xyz;
};

// Under the modelled vp_from_undivided_vertex deviation, (x, y, z) is taken as it is.
template <typename Real>
VertexPoint<Real> vertex_point(const RVec4<Real>& eye_position, const ModelledDeviations& d) {
  if (d.vp_from_undivided_vertex)
    return {Point<Real>{eye_position}, true, RVec3<Real>(eye_position)};
  const bool finite = eye_position.w != Real(0);
  return {Point<Real>{eye_position}, finite,
          finite ? RVec3<Real>(eye_position) / eye_position.w : RVec3<Real>(Real(0))};
}

// What one light contributes at one vertex, independent of the face: VP_pli and att_i spot_i.
template <typename Real>
struct LightAtVertex {
  RVec3<Real> VP_pli;
  Real att_spot;
  bool undefined;
};

template <typename Real>
LightAtVertex<Real> light_at_vertex(const LightSource<Real>& L, const VertexPoint<Real>& V,
                                    const ModelledDeviations& d) {
  if (!L.positional) return {L.VP_directional, L.directional_att_spot, L.directional_undefined};
  const Direction<Real> VP =
      V.finite ? direction_between(V.xyz, L.P_pli_xyz) : direction_between(V.V, L.P_pli);
  LightAtVertex<Real> out{VP.unit, Real(1), !VP.defined};
  if (L.attenuated) out.att_spot = attenuation_factor(VP.distance, L.k0, L.k1, L.k2, out.undefined);
  // P_pli V, from the light to the vertex, is -VP_pli.
  if (L.spot) {
    const Real PV_dot_s = glm::dot(-VP.unit, L.s_dli);
    out.att_spot *= spot_factor_as(d, PV_dot_s, L.cos_c_rli, L.s_rli, out.undefined);
    out.undefined =
        out.undefined || spot_edge_uncertain(PV_dot_s, L.cos_c_rli, RVec3<Real>(-VP.unit), L.s_dli);
  }
  return out;
}

// Spec 2.14.1: h_i = VP_pli + VP_e, VP_e = (0, 0, 1) for an infinite viewer or the unit vector
// from V to the eye for a local one; only its direction matters (n (.) h_i uses the unit h_i).
template <typename Real>
RVec3<Real> unit_half_vector(const RVec3<Real>& VP_pli, const RVec3<Real>& VP_e, bool& zero) {
  const RVec3<Real> h = VP_pli + VP_e;
  const Real length = glm::length(h);
  zero = !(length > Real(0));
  return zero ? RVec3<Real>(Real(0)) : h / length;
}

// s^e with the spec's undefined 0^0 given C's value 1 and reported.
template <typename Real>
Real power(Real base, Real exponent, bool& zero_to_zero) {
  zero_to_zero = base == Real(0) && exponent == Real(0);
  return zero_to_zero ? Real(1) : std::pow(base, exponent);
}

// The specular factor under the modelled zero_shininess_lit deviation (modelled_deviations.h):
// Mesa's LIT with n . VP_pli as both the base and the exponent, in float.
template <typename Real>
Real mesa_zero_shininess_specular(Real n_dot_VP_unclamped) {
  const float d = static_cast<float>(n_dot_VP_unclamped);
  if (!(d > 0.0f)) return Real(0);
  return static_cast<Real>(std::pow(d, std::clamp(d, -128.0f, 128.0f)));
}

// Whether a light's specular term follows the zero_shininess_lit deviation: shininess 0 on the
// faces lit, and att_i spot_i present (a spot, or an attenuated positional light).
template <typename Real, bool kTwoSide>
bool zero_shininess_lit(const LightingSetup<Real>& s, const MaterialTerms<Real>& front,
                        const MaterialTerms<Real>& back, const LightSource<Real>& L) {
  return s.deviations.zero_shininess_lit && front.s_rm == Real(0) &&
         (!kTwoSide || back.s_rm == Real(0)) && (L.spot || (L.positional && L.attenuated));
}

template <typename Real>
struct FaceSum {
  RVec3<Real> primary;
  RVec3<Real> secondary{Real(0)};
};

// One light's terms for one face (normal n), added to sum. kReflection selects (R (.) VP_e)^s_rm
// with R = 2 n (n . VP_pli) - VP_pli in place of GL's (n (.) h_i)^s_rm.
// `mistakes` departs from GL on request only (deliberate_mistakes.h); by default it changes
// nothing.
template <typename Real, bool kSeparateSpecular, bool kReflection>
void add_light(FaceSum<Real>& sum, const MaterialTerms<Real>& m, const LightSource<Real>& L,
               const LightAtVertex<Real>& lv, const RVec3<Real>& n, const RVec3<Real>& VP_e,
               const DeliberateMistakes& mistakes, bool mesa_zero_shininess, bool& undefined) {
  const Real n_dot_VP = clamped_dot(n, lv.VP_pli);
  // The deliberate no_clamp mistake: n . VP_pli unclamped in the diffuse term only.
  const Real diffuse_factor = mistakes.no_clamp ? glm::dot(n, lv.VP_pli) : n_dot_VP;
  RVec3<Real> c = rgb(m.a_cm) * L.a_cli + diffuse_factor * rgb(m.d_cm) * L.d_cli;
  RVec3<Real> specular(Real(0));
  const RVec3<Real> s_cm_s_cli = rgb(m.s_cm) * L.s_cli;
  // f_i = 1 when n (.) VP_pli != 0, else 0 (spec 2.14.1); always 1 under the deliberate
  // specular_without_diffuse_gate mistake.
  const bool f_i = n_dot_VP != Real(0) || mistakes.specular_without_diffuse_gate;
  // f_i jumps at n . VP_pli = 0, and spec 2.1.1 asks only that results be "accurate to about 1
  // part in 10^5": within that of 0 a GL may take either side, so where the jump is visible
  // (more than half an 8-bit step) the colour is undefined.
  const Real n_dot_unclamped = glm::dot(n, lv.VP_pli);
  // Exactly 0 too: the normal comes through the normal matrix, an inverse that a GL computes in
  // its own precision (a rotation's is exact in double, not in float).
  const bool f_i_uncertain = !mistakes.specular_without_diffuse_gate &&
                             std::abs(n_dot_unclamped) <= Real(1e-5) * glm::length(n);
  if (mesa_zero_shininess) {
    // Mesa multiplies even a zero light product, so an infinite power gives NaN.
    const Real p = mesa_zero_shininess_specular(n_dot_unclamped);
    specular = p * s_cm_s_cli;
    // Within the band the two sides are 0 (n . VP <= 0) and (n . VP)^(n . VP), which tends to 1
    // as n . VP falls to 0: the jump is the whole of att_i spot_i s_cm s_cli, whichever side
    // this vertex took.
    if (f_i_uncertain && visible_jump(lv.att_spot, s_cm_s_cli)) undefined = true;
  } else if (const bool colour = s_cm_s_cli != RVec3<Real>(Real(0));
             glm::dot(n, n) > Real(1) || ((f_i || f_i_uncertain) && colour)) {
    // With a zero specular colour, or f_i = 0, the power still matters where it can leave the
    // guaranteed range (beyond_guaranteed_range: a GL computes it before multiplying), which
    // takes a normal longer than 1: (n (.) h_i) <= |n|, and |R| <= 1 for |n| <= 1.
    bool degenerate = false;
    Real base;
    if constexpr (kReflection) {
      const RVec3<Real> R = Real(2) * n * glm::dot(n, lv.VP_pli) - lv.VP_pli;
      base = clamped_dot(R, VP_e);
    } else {
      base = clamped_dot(n, unit_half_vector(lv.VP_pli, VP_e, degenerate));
    }
    bool zero_to_zero = false;
    const Real p = power(base, m.s_rm, zero_to_zero);
    if (f_i) {
      if (colour) specular = p * s_cm_s_cli;
      undefined = undefined || (colour && (degenerate || zero_to_zero));
    }
    undefined = undefined || beyond_guaranteed_range(p);
    if (f_i_uncertain && visible_jump(lv.att_spot * p, s_cm_s_cli)) undefined = true;
  }
  if constexpr (kSeparateSpecular) {
    sum.primary += lv.att_spot * c;
    sum.secondary += lv.att_spot * specular;
  } else {
    sum.primary += lv.att_spot * (c + specular);
  }
}

// Spec 2.14.6: colours are clamped to [0, 1]. A NaN (only possible from non-finite input)
// becomes 0 and marks the result undefined.
template <typename Real>
Real clamp01(Real x, bool& undefined) {
  if (std::isnan(x)) {
    undefined = true;
    return Real(0);
  }
  return std::clamp(x, Real(0), Real(1));
}

template <typename Real>
RVec4<Real> clamp_color(const RVec3<Real>& c, Real alpha, bool& undefined) {
  return {clamp01(c.r, undefined), clamp01(c.g, undefined), clamp01(c.b, undefined),
          clamp01(alpha, undefined)};
}

// The back material as the light products read it under the modelled per_vertex_back_material
// deviation (modelled_deviations.h): red from the back, green and blue from the front, alpha
// and shininess from the back. Not GL.
template <typename Real>
MaterialTerms<Real> per_vertex_back_lights(const MaterialTerms<Real>& back,
                                           const MaterialTerms<Real>& front) {
  MaterialTerms<Real> m = back;
  for (RVec4<Real> MaterialTerms<Real>::*c :
       {&MaterialTerms<Real>::a_cm, &MaterialTerms<Real>::d_cm, &MaterialTerms<Real>::s_cm}) {
    (m.*c).g = (front.*c).g;
    (m.*c).b = (front.*c).b;
  }
  return m;
}

template <typename Real>
FaceSum<Real> emission_and_scene_ambient(const MaterialTerms<Real>& m, const RVec4<Real>& a_cs) {
  return {rgb(m.e_cm) + rgb(m.a_cm) * rgb(a_cs)};
}

template <typename Real, bool kTwoSide, bool kLocalViewer, bool kSeparateSpecular, bool kReflection>
LitColors<Real> lit(const LightingSetup<Real>& s, const RVec4<Real>& eye_position,
                    const RVec3<Real>& n, const RVec4<Real>& color) {
  bool undefined = false;
  const VertexPoint<Real> V = vertex_point(eye_position, s.deviations);
  MaterialTerms<Real> front_scratch, back_scratch;
  const MaterialTerms<Real>& front =
      material_at_vertex(s, s.front, Face::front, color, front_scratch);
  const MaterialTerms<Real>& back =
      kTwoSide ? material_at_vertex(s, s.back, Face::back, color, back_scratch) : front;
  RVec3<Real> VP_e(Real(0), Real(0), Real(1));
  if constexpr (kLocalViewer) {
    const Direction<Real> to_eye = direction_between(V.V, Point<Real>{RVec4<Real>(0, 0, 0, 1)});
    VP_e = to_eye.unit;
    undefined = !to_eye.defined;
  }
  FaceSum<Real> front_sum = emission_and_scene_ambient(front, s.a_cs);
  FaceSum<Real> back_sum = emission_and_scene_ambient(back, s.a_cs);
  MaterialTerms<Real> mixed_scratch;
  const MaterialTerms<Real>& back_lights =
      kTwoSide && s.deviations.per_vertex_back_material
          ? (mixed_scratch = per_vertex_back_lights(back, front))
          : back;
  for (int i = 0; i < s.light_count; ++i) {
    const LightSource<Real>& L = s.lights[i];
    const LightAtVertex<Real> lv = light_at_vertex(L, V, s.deviations);
    undefined = undefined || lv.undefined;
    const bool mesa_zero_shininess = zero_shininess_lit<Real, kTwoSide>(s, front, back, L);
    // Outside the cone or attenuated to nothing (Mesa multiplies by the 0 all the same). With a
    // normal longer than 1 the light still runs, for beyond_guaranteed_range: a GL computes the
    // power before multiplying it by att_i spot_i = 0.
    if (lv.att_spot == Real(0) && !mesa_zero_shininess && !(glm::dot(n, n) > Real(1))) continue;
    add_light<Real, kSeparateSpecular, kReflection>(front_sum, front, L, lv, n, VP_e, s.mistakes,
                                                    mesa_zero_shininess, undefined);
    // Spec 2.14.1: the back colour uses the back material and the normal -n.
    if constexpr (kTwoSide)
      add_light<Real, kSeparateSpecular, kReflection>(back_sum, back_lights, L, lv, -n, VP_e,
                                                      s.mistakes, mesa_zero_shininess, undefined);
  }
  // Spec 2.14.1: the alpha of the lit colour is the diffuse material's; c_sec's alpha is 1.
  LitColors<Real> out;
  out.front_primary = clamp_color(front_sum.primary, front.d_cm.a, undefined);
  out.front_secondary = clamp_color(front_sum.secondary, Real(1), undefined);
  if constexpr (kTwoSide) {
    out.back_primary = clamp_color(back_sum.primary, back.d_cm.a, undefined);
    out.back_secondary = clamp_color(back_sum.secondary, Real(1), undefined);
  } else {
    out.back_primary = out.front_primary;
    out.back_secondary = out.front_secondary;
  }
  out.undefined = undefined;
  return out;
}

// Spec 2.14: with lighting disabled the colour is the current colour (clamped, 2.14.6), and the
// secondary colour the current secondary colour, (0, 0, 0, 1) by default (table 6.5).
template <typename Real>
LitColors<Real> unlit(const LightingSetup<Real>&, const RVec4<Real>&, const RVec3<Real>&,
                      const RVec4<Real>& color) {
  LitColors<Real> out;
  out.front_primary = clamp_color(rgb(color), color.a, out.undefined);
  out.front_secondary = RVec4<Real>(0, 0, 0, 1);
  out.back_primary = out.front_primary;
  out.back_secondary = out.front_secondary;
  return out;
}

// The key: bit 0 two-sided, 1 local viewer, 2 separate specular, 3 reflection specular.
template <typename Real, std::size_t kKey>
LitColors<Real> lit_for_key(const LightingSetup<Real>& s, const RVec4<Real>& V,
                            const RVec3<Real>& n, const RVec4<Real>& color) {
  return lit<Real, (kKey & 1) != 0, (kKey & 2) != 0, (kKey & 4) != 0, (kKey & 8) != 0>(s, V, n,
                                                                                       color);
}

template <typename Real, std::size_t... kKeys>
constexpr std::array<LightingFunction<Real>, sizeof...(kKeys)> lit_table(
    std::index_sequence<kKeys...>) {
  return {&lit_for_key<Real, kKeys>...};
}

}  // namespace

template <typename Real>
LightingFunction<Real> lighting_function_for(const Features& f) {
  if (!f.lighting) return &unlit<Real>;
  static constexpr auto table = lit_table<Real>(std::make_index_sequence<16>());
  const std::size_t key = (f.two_side ? 1u : 0u) | (f.local_viewer ? 2u : 0u) |
                          (f.separate_specular ? 4u : 0u) | (f.reflection_specular ? 8u : 0u);
  return table[key];
}

template LightingFunction<float> lighting_function_for<float>(const Features&);
template LightingFunction<double> lighting_function_for<double>(const Features&);

}  // namespace glc
