#include "harness/stability/lighting_factors.h"

#include <algorithm>
#include <cmath>

namespace glc {
namespace {

bool finite3(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void check(VertexFactors& f, const std::string& name, double value) {
  if (!std::isfinite(value)) f.nonfinite.push_back(name);
}

glm::dvec3 rgb(const glm::dvec4& c) {
  return glm::dvec3(c);
}

}  // namespace

template <typename Real>
VertexFactors light_factors(const DrawSetup<Real>& setup, const glm::dvec4& eye_position,
                            const glm::dvec3& eye_normal) {
  VertexFactors out;
  out.eye_position = eye_position;
  out.eye_normal = eye_normal;
  const LightingSetup<Real>& s = setup.lighting;
  out.light_count = s.light_count;
  const RVec4<Real> Vh(eye_position);
  const RVec3<Real> n(eye_normal);
  const bool finite = Vh.w != Real(0);
  const RVec3<Real> V = finite ? RVec3<Real>(Vh) / Vh.w : RVec3<Real>(Real(0));
  // Spec 2.14.1: VP_e = (0, 0, 1) for an infinite viewer, else the unit vector from V to the eye.
  RVec3<Real> VP_e(Real(0), Real(0), Real(1));
  if (setup.features.local_viewer)
    VP_e = direction_between(Point<Real>{Vh}, Point<Real>{RVec4<Real>(0, 0, 0, 1)}).unit;
  for (int i = 0; i < s.light_count; ++i) {
    const LightSource<Real>& L = s.lights[i];
    LightFactors& lf = out.lights[i];
    bool undefined = false;
    RVec3<Real> VP = L.VP_directional;
    if (L.positional) {
      // Spec 2.14.1: VP_pli = P_pli - V (the P1P2 rule of 2.14.1), its length the distance.
      const Direction<Real> d =
          finite ? direction_between(V, L.P_pli_xyz) : direction_between(Point<Real>{Vh}, L.P_pli);
      VP = d.unit;
      if (L.attenuated) lf.att = attenuation_factor(d.distance, L.k0, L.k1, L.k2, undefined);
      if (L.spot)
        lf.spot = spot_factor(glm::dot(-d.unit, L.s_dli), L.cos_c_rli, L.s_rli, undefined);
    } else {
      lf.att = L.directional_att_spot;  // att_i spot_i, the same at every vertex
    }
    const Real n_dot_VP = std::max(glm::dot(n, VP), Real(0));
    lf.n_dot_VP = n_dot_VP;
    // f_i = 1 when n (.) VP_pli != 0 (spec 2.14.1); h_i = VP_pli + VP_e, used as a unit vector.
    if (n_dot_VP != Real(0)) {
      const RVec3<Real> h = VP + VP_e;
      const Real length = glm::length(h);
      const Real n_dot_h = length > Real(0) ? std::max(glm::dot(n, h / length), Real(0)) : Real(0);
      // 0^0 is taken as 1, as the reference does (lighting.h).
      lf.specular = n_dot_h == Real(0) && s.front.s_rm == Real(0)
                        ? 1.0
                        : static_cast<double>(std::pow(n_dot_h, s.front.s_rm));
    }
    const std::string name = "light " + std::to_string(i) + " ";
    check(out, name + "att", lf.att);
    check(out, name + "spot", lf.spot);
    check(out, name + "n.VP", lf.n_dot_VP);
    check(out, name + "(n.h)^s", lf.specular);
  }
  return out;
}

template <typename Real>
VertexFactors vertex_factors(const DrawSetup<Real>& setup, const Vertex& vertex) {
  const EyeVertex<Real> e = transform_vertex(setup, vertex);
  VertexFactors out = light_factors(setup, glm::dvec4(e.eye_position), glm::dvec3(e.eye_normal));
  if (!finite3(glm::dvec3(e.eye_position)) || !std::isfinite(double(e.eye_position.w)))
    out.nonfinite.insert(out.nonfinite.begin(), "eye position");
  if (!finite3(glm::dvec3(e.eye_normal))) out.nonfinite.insert(out.nonfinite.begin(), "eye normal");
  return out;
}

glm::dvec3 color_from_factors(const DrawSetup<double>& setup, const VertexFactors& f,
                              const glm::dvec4& current_color) {
  if (!setup.features.lighting) return glm::clamp(rgb(current_color), 0.0, 1.0);
  const LightingSetup<double>& s = setup.lighting;
  const MaterialTerms<double>& m = s.front;
  // Spec 2.14.1: e_cm + a_cm a_cs + sum_i att_i spot_i [...].
  glm::dvec3 c = rgb(m.e_cm) + rgb(m.a_cm) * rgb(s.a_cs);
  for (int i = 0; i < f.light_count; ++i) {
    const LightSource<double>& L = s.lights[i];
    const LightFactors& lf = f.lights[i];
    const double att_spot = lf.att * lf.spot;
    if (att_spot == 0) continue;  // a NaN factor is carried into c, where it shows
    c += att_spot * (rgb(m.a_cm) * L.a_cli + lf.n_dot_VP * rgb(m.d_cm) * L.d_cli +
                     lf.specular * rgb(m.s_cm) * L.s_cli);
  }
  // Spec 2.14.6: clamped to [0, 1].
  return glm::clamp(c, 0.0, 1.0);
}

std::vector<TermBlame> blame_terms(const DrawSetup<double>& d, const DrawSetup<float>& f,
                                   const Vertex& vertex) {
  const VertexFactors fd = vertex_factors(d, vertex);
  const VertexFactors ff = vertex_factors(f, vertex);
  const glm::dvec3 reference = color_from_factors(d, fd, vertex.color);
  const auto lsb = [&](const VertexFactors& mixed) {
    const glm::dvec3 c = color_from_factors(d, mixed, vertex.color);
    double out = 0;
    for (int k = 0; k < 3; ++k) {
      const double diff = std::abs(255 * (c[k] - reference[k]));
      out = std::max(out, std::isnan(diff) ? 255.0 : diff);
    }
    return out;
  };
  std::vector<TermBlame> out;
  // The vertex stage: every factor in double, from float's eye position and normal.
  out.push_back({"vertex stage (eye position, normal)",
                 lsb(light_factors(d, ff.eye_position, ff.eye_normal)),
                 glm::length(glm::dvec3(ff.eye_position - fd.eye_position)),
                 glm::length(ff.eye_normal - fd.eye_normal)});
  for (int i = 0; i < fd.light_count; ++i) {
    const std::string name = "light " + std::to_string(i) + " ";
    const auto swap = [&](double LightFactors::*member, const std::string& term) {
      VertexFactors mixed = fd;
      mixed.lights[i].*member = ff.lights[i].*member;
      out.push_back({name + term, lsb(mixed), ff.lights[i].*member, fd.lights[i].*member});
    };
    swap(&LightFactors::att, "att");
    swap(&LightFactors::spot, "spot");
    swap(&LightFactors::n_dot_VP, "diffuse n.VP");
    swap(&LightFactors::specular, "specular (n.h)^s");
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const TermBlame& a, const TermBlame& b) { return a.lsb > b.lsb; });
  return out;
}

template VertexFactors vertex_factors<float>(const DrawSetup<float>&, const Vertex&);
template VertexFactors vertex_factors<double>(const DrawSetup<double>&, const Vertex&);
template VertexFactors light_factors<float>(const DrawSetup<float>&, const glm::dvec4&,
                                            const glm::dvec3&);
template VertexFactors light_factors<double>(const DrawSetup<double>&, const glm::dvec4&,
                                             const glm::dvec3&);

}  // namespace glc
