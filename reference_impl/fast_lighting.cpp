// The block form of lighting_equation.cpp. Every step below names the step of that file it
// repeats; the operands and their order are the same, so each lane gets the bits the
// straightforward evaluator gives for its fragment:
//   c = e_cm + a_cm * a_cs
//       + sum_i att_i spot_i [a_cm * a_cli + (n (.) VP_pli) d_cm * d_cli
//                             + f_i (n (.) h_i)^s_rm s_cm * s_cli]            (spec 2.14.1)
#include "reference_impl/fast_lighting.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include "reference_impl/fragment.h"
#include "reference_impl/lighting_equation.h"

namespace glc {
namespace {

// `condition ? a : b` as bit masks, so that the compiler has no branch to move the computation
// of a or b into (a division, which it then may not vectorize). The value is a or b, bit for bit.
template <typename Real>
Real select(bool condition, Real a, Real b) {
  using Bits = std::conditional_t<sizeof(Real) == 8, std::uint64_t, std::uint32_t>;
  const Bits mask = Bits(0) - static_cast<Bits>(condition);
  return std::bit_cast<Real>((std::bit_cast<Bits>(a) & mask) | (std::bit_cast<Bits>(b) & ~mask));
}

template <typename Real>
Real kept_or_zero(bool keep, Real x) {
  return select(keep, x, Real(0));
}

// A direction per lane: the unit vector, the distance (unit_direction in geometry.h).
template <typename Real>
struct DirectionLanes {
  Lanes<Real> x{}, y{}, z{}, distance{};
};

// unit_direction(d, true) of geometry.h per lane: d / ||d||, or the zero vector (flagged) when
// ||d|| is 0 or not finite.
template <typename Real>
void unit_direction_lanes(const Lanes<Real>& dx, const Lanes<Real>& dy, const Lanes<Real>& dz,
                          DirectionLanes<Real>& out, LaneFlags& undefined) {
  Lanes<Real> squared, length;
  for (int i = 0; i < kLanes; ++i) squared[i] = dx[i] * dx[i] + dy[i] * dy[i] + dz[i] * dz[i];
  sqrt_lanes(squared, length);
  for (int i = 0; i < kLanes; ++i) {
    // Every quotient is computed and the unwanted ones dropped, so that the loop has no branch.
    // length > 0 and finite (a non-negative length is finite when it is at most the largest
    // finite value), written without a branch.
    const bool defined = (length[i] > Real(0)) & (length[i] <= std::numeric_limits<Real>::max());
    out.x[i] = kept_or_zero(defined, dx[i] / length[i]);
    out.y[i] = kept_or_zero(defined, dy[i] / length[i]);
    out.z[i] = kept_or_zero(defined, dz[i] / length[i]);
    out.distance[i] = kept_or_zero(defined, length[i]);
    undefined[i] |= static_cast<std::uint8_t>(!defined);
  }
}

// One face's running sums (FaceSum in lighting_equation.cpp).
template <typename Real>
struct FaceLanes {
  Lanes<Real> pr{}, pg{}, pb{};  // primary
  Lanes<Real> sr{}, sg{}, sb{};  // secondary, separate specular only
};

// emission_and_scene_ambient: e_cm + a_cm * a_cs (spec 2.14.1), the same for every lane.
template <typename Real>
void start_face(FaceLanes<Real>& f, const MaterialTerms<Real>& m, const RVec4<Real>& a_cs) {
  const RVec3<Real> start = RVec3<Real>(m.e_cm) + RVec3<Real>(m.a_cm) * RVec3<Real>(a_cs);
  f.pr.fill(start.r);
  f.pg.fill(start.g);
  f.pb.fill(start.b);
  f.sr.fill(Real(0));
  f.sg.fill(Real(0));
  f.sb.fill(Real(0));
}

// light_at_vertex: VP_pli and att_i spot_i of one light at every lane, and which lanes the
// light reaches at all (att_i spot_i != 0).
template <typename Real>
struct LightLanes {
  DirectionLanes<Real> VP;
  Lanes<Real> att_spot{};
  LaneFlags active{};
};

template <typename Real>
void light_at_lanes(const LightSource<Real>& L, const Lanes<Real>& Px, const Lanes<Real>& Py,
                    const Lanes<Real>& Pz, int count, LightLanes<Real>& lv, LaneFlags& undefined) {
  if (!L.positional) {
    // Directional: VP_pli and att_i spot_i were computed once per draw (lighting_setup.cpp).
    lv.VP.x.fill(L.VP_directional.x);
    lv.VP.y.fill(L.VP_directional.y);
    lv.VP.z.fill(L.VP_directional.z);
    lv.att_spot.fill(L.directional_att_spot);
    if (L.directional_undefined) undefined.fill(1);
  } else {
    // direction_between(V, P_pli) of finite points: P_pli - V, then its unit vector (spec
    // 2.14.1, P1P2).
    Lanes<Real> dx, dy, dz;
    for (int i = 0; i < kLanes; ++i) {
      dx[i] = L.P_pli_xyz.x - Px[i];
      dy[i] = L.P_pli_xyz.y - Py[i];
      dz[i] = L.P_pli_xyz.z - Pz[i];
    }
    unit_direction_lanes(dx, dy, dz, lv.VP, undefined);
    lv.att_spot.fill(Real(1));
    // att_i (spec 2.14.1), the scalar function itself per lane.
    if (L.attenuated)
      for (int i = 0; i < count; ++i) {
        bool u = false;
        lv.att_spot[i] = attenuation_factor(lv.VP.distance[i], L.k0, L.k1, L.k2, u);
        undefined[i] |= u ? 1 : 0;
      }
    // spot_i (spec 2.14.1) from P_pli V . s_dli, P_pli V = -VP_pli.
    if (L.spot)
      for (int i = 0; i < count; ++i) {
        const Real PV_dot_s =
            -lv.VP.x[i] * L.s_dli.x + -lv.VP.y[i] * L.s_dli.y + -lv.VP.z[i] * L.s_dli.z;
        bool u = false;
        lv.att_spot[i] *= spot_factor(PV_dot_s, L.cos_c_rli, L.s_rli, u);
        undefined[i] |=
            u || spot_edge_uncertain(PV_dot_s, L.cos_c_rli,
                                     RVec3<Real>(-lv.VP.x[i], -lv.VP.y[i], -lv.VP.z[i]), L.s_dli)
                ? 1
                : 0;
      }
  }
  // Outside the cone or attenuated to nothing: the light adds nothing, not even its flags.
  for (int i = 0; i < kLanes; ++i) lv.active[i] = lv.att_spot[i] != Real(0) ? 1 : 0;
}

// add_light: one light's terms for one face, normal (nx, ny, nz), added to the lanes the light
// reaches.
template <typename Real, bool kSeparateSpecular, bool kReflection>
void add_light_lanes(FaceLanes<Real>& sum, const MaterialTerms<Real>& m, const LightSource<Real>& L,
                     const LightLanes<Real>& lv, const Lanes<Real>& nx, const Lanes<Real>& ny,
                     const Lanes<Real>& nz, const DirectionLanes<Real>& VP_e,
                     const DeliberateMistakes& mistakes, int count, LaneFlags& undefined) {
  const RVec3<Real> a_cm_a_cli = RVec3<Real>(m.a_cm) * L.a_cli;
  const RVec3<Real> d_cm = RVec3<Real>(m.d_cm);
  const RVec3<Real> s_cm_s_cli = RVec3<Real>(m.s_cm) * L.s_cli;
  Lanes<Real> n_dot, cr, cg, cb;
  LaneFlags f_i{}, f_i_uncertain{};
  for (int i = 0; i < kLanes; ++i) {
    n_dot[i] = nx[i] * lv.VP.x[i] + ny[i] * lv.VP.y[i] + nz[i] * lv.VP.z[i];
    // n (.) VP_pli = max(n . VP_pli, 0), std::max's (a < b) ? b : a.
    const Real n_dot_VP = select(n_dot[i] < Real(0), Real(0), n_dot[i]);
    const Real diffuse_factor = select(mistakes.no_clamp, n_dot[i], n_dot_VP);
    cr[i] = a_cm_a_cli.r + diffuse_factor * d_cm.r * L.d_cli.r;
    cg[i] = a_cm_a_cli.g + diffuse_factor * d_cm.g * L.d_cli.g;
    cb[i] = a_cm_a_cli.b + diffuse_factor * d_cm.b * L.d_cli.b;
    f_i[i] = (n_dot_VP != Real(0)) | mistakes.specular_without_diffuse_gate ? 1 : 0;
    // add_light's f_i_uncertain: |n . VP_pli| within 1e-5 |n| of 0 (spec 2.1.1's accuracy).
    const Real n_length = std::sqrt(nx[i] * nx[i] + ny[i] * ny[i] + nz[i] * nz[i]);
    f_i_uncertain[i] =
        !mistakes.specular_without_diffuse_gate && std::abs(n_dot[i]) <= Real(1e-5) * n_length;
  }
  Lanes<Real> sr{}, sg{}, sb{};  // the specular term, zero where it is not evaluated
  // As add_light: with a zero specular colour only a normal longer than 1 can take the power
  // beyond the guaranteed range, so only then is it evaluated.
  const bool colour = s_cm_s_cli != RVec3<Real>(Real(0));
  bool long_normal = false;
  for (int i = 0; i < count; ++i)
    long_normal |= nx[i] * nx[i] + ny[i] * ny[i] + nz[i] * nz[i] > Real(1);
  if (colour || long_normal) {
    Lanes<Real> base;
    LaneFlags degenerate{};
    if constexpr (kReflection) {
      // R = 2 n (n . VP_pli) - VP_pli, base (R (.) VP_e).
      for (int i = 0; i < kLanes; ++i) {
        const Real Rx = Real(2) * nx[i] * n_dot[i] - lv.VP.x[i];
        const Real Ry = Real(2) * ny[i] * n_dot[i] - lv.VP.y[i];
        const Real Rz = Real(2) * nz[i] * n_dot[i] - lv.VP.z[i];
        const Real d = Rx * VP_e.x[i] + Ry * VP_e.y[i] + Rz * VP_e.z[i];
        base[i] = select(d < Real(0), Real(0), d);
      }
    } else {
      // unit_half_vector: h_i = VP_pli + VP_e, its unit vector or 0, then n (.) h_i.
      Lanes<Real> hx, hy, hz, squared, length;
      for (int i = 0; i < kLanes; ++i) {
        hx[i] = lv.VP.x[i] + VP_e.x[i];
        hy[i] = lv.VP.y[i] + VP_e.y[i];
        hz[i] = lv.VP.z[i] + VP_e.z[i];
        squared[i] = hx[i] * hx[i] + hy[i] * hy[i] + hz[i] * hz[i];
      }
      sqrt_lanes(squared, length);
      for (int i = 0; i < kLanes; ++i) {
        const bool nonzero = length[i] > Real(0);
        const Real ux = kept_or_zero(nonzero, hx[i] / length[i]);
        const Real uy = kept_or_zero(nonzero, hy[i] / length[i]);
        const Real uz = kept_or_zero(nonzero, hz[i] / length[i]);
        const Real d = nx[i] * ux + ny[i] * uy + nz[i] * uz;
        base[i] = select(d < Real(0), Real(0), d);
        degenerate[i] = static_cast<std::uint8_t>(!nonzero);
      }
    }
    // power(): s^e with 0^0 taken as 1 and flagged; the library's pow for the rest.
    for (int i = 0; i < count; ++i) {
      const bool uncertain = f_i_uncertain[i] && colour;
      const bool long_lane = nx[i] * nx[i] + ny[i] * ny[i] + nz[i] * nz[i] > Real(1);
      if (!lv.active[i] || !(long_lane || ((f_i[i] || f_i_uncertain[i]) && colour))) continue;
      const bool zero_to_zero = base[i] == Real(0) && m.s_rm == Real(0);
      const Real p = zero_to_zero ? Real(1) : std::pow(base[i], m.s_rm);
      if (uncertain && visible_jump(lv.att_spot[i] * p, s_cm_s_cli)) undefined[i] = 1;
      undefined[i] |= beyond_guaranteed_range(p) ? 1 : 0;
      if (!f_i[i]) continue;
      const Real q = colour ? p : Real(0);  // a zero colour adds nothing, even past the range
      sr[i] = q * s_cm_s_cli.r;
      sg[i] = q * s_cm_s_cli.g;
      sb[i] = q * s_cm_s_cli.b;
      undefined[i] |= colour && (degenerate[i] || zero_to_zero) ? 1 : 0;
    }
  }
  // The lanes the light does not reach keep their sums.
  for (int i = 0; i < kLanes; ++i) {
    const bool active = lv.active[i] != 0;
    const Real att = lv.att_spot[i];
    if constexpr (kSeparateSpecular) {
      const Real pr = sum.pr[i] + att * cr[i], pg = sum.pg[i] + att * cg[i];
      const Real pb = sum.pb[i] + att * cb[i], sr_ = sum.sr[i] + att * sr[i];
      const Real sg_ = sum.sg[i] + att * sg[i], sb_ = sum.sb[i] + att * sb[i];
      sum.pr[i] = select(active, pr, sum.pr[i]);
      sum.pg[i] = select(active, pg, sum.pg[i]);
      sum.pb[i] = select(active, pb, sum.pb[i]);
      sum.sr[i] = select(active, sr_, sum.sr[i]);
      sum.sg[i] = select(active, sg_, sum.sg[i]);
      sum.sb[i] = select(active, sb_, sum.sb[i]);
    } else {
      const Real pr = sum.pr[i] + att * (cr[i] + sr[i]);
      const Real pg = sum.pg[i] + att * (cg[i] + sg[i]);
      const Real pb = sum.pb[i] + att * (cb[i] + sb[i]);
      sum.pr[i] = select(active, pr, sum.pr[i]);
      sum.pg[i] = select(active, pg, sum.pg[i]);
      sum.pb[i] = select(active, pb, sum.pb[i]);
    }
  }
}

// clamp01(x, undefined) of lighting_equation.cpp: a NaN becomes 0 and is flagged (spec 2.14.6).
template <typename Real>
Real clamp_flagged(Real x, std::uint8_t& undefined) {
  if (std::isnan(x)) {
    undefined = 1;
    return Real(0);
  }
  return std::clamp(x, Real(0), Real(1));
}

// clamp_color for both colours of a face, then the colour sum (spec 3.9) when it is the face
// shown. The clamped() render.cpp applies before the sum changes nothing on values already in
// [0, 1].
template <typename Real>
void finish_face(const FaceLanes<Real>& f, Real alpha, bool shown, PhongLanes<Real>& out,
                 int count) {
  for (int i = 0; i < count; ++i) {
    std::uint8_t& u = out.undefined[i];
    const Real pr = clamp_flagged(f.pr[i], u), pg = clamp_flagged(f.pg[i], u);
    const Real pb = clamp_flagged(f.pb[i], u), pa = clamp_flagged(alpha, u);
    const Real sr = clamp_flagged(f.sr[i], u), sg = clamp_flagged(f.sg[i], u);
    const Real sb = clamp_flagged(f.sb[i], u);
    if (!shown) continue;
    out.r[i] = clamp01(pr + sr);
    out.g[i] = clamp01(pg + sg);
    out.b[i] = clamp01(pb + sb);
    out.a[i] = clamp01(pa);
  }
}

// One fragment through the straightforward evaluator, as render.cpp's shade_phong calls it.
template <typename Real>
void light_one(const DrawSetup<Real>& setup, PhongLanes<Real>& l, int i, bool back) {
  const LitColors<Real> lit = light(setup, RVec4<Real>(l.Vx[i], l.Vy[i], l.Vz[i], l.Vw[i]),
                                    RVec3<Real>(l.nx[i], l.ny[i], l.nz[i]),
                                    RVec4<Real>(l.cr[i], l.cg[i], l.cb[i], l.ca[i]));
  const RVec4<Real> c = back ? color_sum(clamped(lit.back_primary), clamped(lit.back_secondary))
                             : color_sum(clamped(lit.front_primary), clamped(lit.front_secondary));
  l.r[i] = c.r;
  l.g[i] = c.g;
  l.b[i] = c.b;
  l.a[i] = c.a;
  l.undefined[i] |= lit.undefined ? 1 : 0;
}

template <typename Real>
void light_each(const DrawSetup<Real>& setup, PhongLanes<Real>& l, int count, bool back) {
  for (int i = 0; i < count; ++i) light_one(setup, l, i, back);
}

// lit<...> of lighting_equation.cpp on the lanes whose V is finite; the others go through
// light_one.
template <typename Real, bool kTwoSide, bool kLocalViewer, bool kSeparateSpecular, bool kReflection>
void lit_lanes(const DrawSetup<Real>& setup, PhongLanes<Real>& l, int count, bool back) {
  const LightingSetup<Real>& s = setup.lighting;
  const LaneFlags incoming = l.undefined;
  // vertex_point: V's (x, y, z) / w where w != 0.
  Lanes<Real> Px, Py, Pz;
  for (int i = 0; i < kLanes; ++i) {
    Px[i] = l.Vx[i] / l.Vw[i];
    Py[i] = l.Vy[i] / l.Vw[i];
    Pz[i] = l.Vz[i] / l.Vw[i];
  }
  LaneFlags undefined{};
  DirectionLanes<Real> VP_e;
  if constexpr (kLocalViewer) {
    // direction_between(V, (0, 0, 0, 1)): (0, 0, 0) - V, then its unit vector.
    Lanes<Real> dx, dy, dz;
    for (int i = 0; i < kLanes; ++i) {
      dx[i] = Real(0) - Px[i];
      dy[i] = Real(0) - Py[i];
      dz[i] = Real(0) - Pz[i];
    }
    unit_direction_lanes(dx, dy, dz, VP_e, undefined);
  } else {
    VP_e.z.fill(Real(1));  // VP_e = (0, 0, 1), the infinite viewer
  }
  FaceLanes<Real> front, back_sum;
  start_face(front, s.front, s.a_cs);
  if constexpr (kTwoSide) start_face(back_sum, s.back, s.a_cs);
  Lanes<Real> minus_nx, minus_ny, minus_nz;
  if constexpr (kTwoSide)
    for (int i = 0; i < kLanes; ++i) {
      minus_nx[i] = -l.nx[i];
      minus_ny[i] = -l.ny[i];
      minus_nz[i] = -l.nz[i];
    }
  LightLanes<Real> lv;
  for (int light = 0; light < s.light_count; ++light) {
    const LightSource<Real>& L = s.lights[light];
    light_at_lanes(L, Px, Py, Pz, count, lv, undefined);
    add_light_lanes<Real, kSeparateSpecular, kReflection>(front, s.front, L, lv, l.nx, l.ny, l.nz,
                                                          VP_e, s.mistakes, count, undefined);
    // Spec 2.14.1: the back colour uses the back material and the normal -n.
    if constexpr (kTwoSide)
      add_light_lanes<Real, kSeparateSpecular, kReflection>(back_sum, s.back, L, lv, minus_nx,
                                                            minus_ny, minus_nz, VP_e, s.mistakes,
                                                            count, undefined);
  }
  for (int i = 0; i < count; ++i) l.undefined[i] |= undefined[i];
  // Spec 2.14.1: the alpha of the lit colour is the diffuse material's.
  finish_face(front, s.front.d_cm.a, !(kTwoSide && back), l, count);
  if constexpr (kTwoSide) finish_face(back_sum, s.back.d_cm.a, back, l, count);
  // V at infinity (w = 0): the spec's P1P2 rules for points at infinity, straightforwardly.
  for (int i = 0; i < count; ++i)
    if (l.Vw[i] == Real(0)) {
      l.undefined[i] = incoming[i];
      light_one(setup, l, i, back);
    }
}

template <typename Real, std::size_t kKey>
void lit_lanes_for_key(const DrawSetup<Real>& setup, PhongLanes<Real>& l, int count, bool back) {
  lit_lanes<Real, (kKey & 1) != 0, (kKey & 2) != 0, (kKey & 4) != 0, (kKey & 8) != 0>(setup, l,
                                                                                      count, back);
}

template <typename Real, std::size_t... kKeys>
constexpr std::array<BlockLighting<Real>, sizeof...(kKeys)> lit_lanes_table(
    std::index_sequence<kKeys...>) {
  return {&lit_lanes_for_key<Real, kKeys>...};
}

}  // namespace

template <typename Real>
BlockLighting<Real> block_lighting_for(const Features& f) {
  // Without lighting render.cpp shades as fixed function; with colour material the material
  // varies per fragment (spec 2.14.3), which the lanes above hold constant.
  if (!f.lighting || f.color_material) return &light_each<Real>;
  static constexpr auto table = lit_lanes_table<Real>(std::make_index_sequence<16>());
  const std::size_t key = (f.two_side ? 1u : 0u) | (f.local_viewer ? 2u : 0u) |
                          (f.separate_specular ? 4u : 0u) | (f.reflection_specular ? 8u : 0u);
  return table[key];
}

template BlockLighting<float> block_lighting_for<float>(const Features&);
template BlockLighting<double> block_lighting_for<double>(const Features&);

}  // namespace glc
