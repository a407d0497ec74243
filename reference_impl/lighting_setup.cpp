// Per-draw preparation of the lighting equation (spec 2.14.1): the enabled lights in eye
// coordinates, the materials, and the evaluator chosen from the draw's features.
#include <cmath>

#include "reference_impl/lighting.h"
#include "reference_impl/lighting_equation.h"

namespace glc {
namespace {

template <typename Real>
MaterialTerms<Real> material_terms(const Material& m) {
  return {RVec4<Real>(m.ambient), RVec4<Real>(m.diffuse), RVec4<Real>(m.specular),
          RVec4<Real>(m.emission), static_cast<Real>(m.shininess)};
}

// The light's position and spot direction are those of glLightfv time, transformed by the
// modelview then current (spec 2.14.1; state.h).
template <typename Real>
LightSource<Real> light_source(const Light& l, bool spot, bool attenuated,
                               const ModelledDeviations& deviations) {
  LightSource<Real> L;
  L.a_cli = RVec3<Real>(l.ambient);
  L.d_cli = RVec3<Real>(l.diffuse);
  L.s_cli = RVec3<Real>(l.specular);
  L.P_pli = Point<Real>{RVec4<Real>(l.eye_position())};
  L.positional = L.P_pli.h.w != Real(0);
  if (L.positional) L.P_pli_xyz = RVec3<Real>(L.P_pli.h) / L.P_pli.h.w;
  L.attenuated = attenuated;
  L.k0 = static_cast<Real>(l.constant_attenuation);
  L.k1 = static_cast<Real>(l.linear_attenuation);
  L.k2 = static_cast<Real>(l.quadratic_attenuation);
  L.spot = spot;
  const RVec3<Real> s_dl(l.eye_spot_direction());
  const Real s_length = glm::length(s_dl);
  L.spot_direction_zero = !(s_length > Real(0));
  L.s_dli = L.spot_direction_zero ? RVec3<Real>(Real(0)) : s_dl / s_length;
  L.s_rli = static_cast<Real>(l.spot_exponent);
  L.cos_c_rli = static_cast<Real>(cos_degrees(l.spot_cutoff));
  if (L.positional) return L;
  // Directional light: VP_pli is the unit (x, y, z) of P_pli, the same at every vertex, and so
  // are att_i = 1 and spot_i, computed from P_pli V = -VP_pli (spec 2.14.1).
  const Direction<Real> VP = direction_between(Point<Real>{RVec4<Real>(0, 0, 0, 1)}, L.P_pli);
  L.VP_directional = VP.unit;
  L.directional_undefined = !VP.defined || (spot && L.spot_direction_zero);
  if (spot) {
    const Real PV_dot_s = glm::dot(-VP.unit, L.s_dli);
    L.directional_att_spot =
        spot_factor_as(deviations, PV_dot_s, L.cos_c_rli, L.s_rli, L.directional_undefined);
    L.directional_undefined =
        L.directional_undefined ||
        spot_edge_uncertain(PV_dot_s, L.cos_c_rli, RVec3<Real>(-VP.unit), L.s_dli);
  }
  return L;
}

template <typename Real>
LightingSetup<Real> lighting_setup(const FixedFunctionState& state, const Features& f,
                                   const ModelledDeviations& deviations) {
  LightingSetup<Real> s;
  s.evaluate = lighting_function_for<Real>(f);
  s.front = material_terms<Real>(state.front_material);
  s.back = material_terms<Real>(state.back_material);
  s.a_cs = RVec4<Real>(state.light_model.ambient);
  s.color_material = f.color_material;
  s.color_material_state = state.color_material;
  for (int i = 0; i < kMaxLights; ++i) {
    const auto bit = static_cast<std::uint8_t>(1u << i);
    if ((f.enabled_lights & bit) == 0) continue;
    s.lights[s.light_count++] = light_source<Real>(state.lights[i], (f.spot_lights & bit) != 0,
                                                   (f.attenuated_lights & bit) != 0, deviations);
  }
  return s;
}

}  // namespace

template <typename Real>
DrawSetup<Real> make_draw_setup(const Draw& draw, const DeliberateMistakes& mistakes,
                                const ModelledDeviations& deviations) {
  DrawSetup<Real> setup;
  setup.features = draw.features();
  setup.vertex = make_vertex_transform<Real>(draw.modelview, draw.projection, draw.state.enable);
  setup.vertex.modelview_normal = mistakes.modelview_normal;
  setup.lighting = lighting_setup<Real>(draw.state, setup.features, deviations);
  setup.lighting.mistakes = mistakes;
  setup.lighting.deviations = deviations;
  return setup;
}

template <typename Real>
EyeVertex<Real> transform_vertex(const DrawSetup<Real>& setup, const Vertex& vertex) {
  return transform_vertex(setup.vertex, vertex);
}

template <typename Real>
LitColors<Real> light(const DrawSetup<Real>& setup, const RVec4<Real>& eye_position,
                      const RVec3<Real>& eye_normal, const RVec4<Real>& color) {
  return setup.lighting.evaluate(setup.lighting, eye_position, eye_normal, color);
}

#define GLC_INSTANTIATE_SHADING_INTERFACE(Real)                                           \
  template DrawSetup<Real> make_draw_setup<Real>(const Draw&, const DeliberateMistakes&,  \
                                                 const ModelledDeviations&);              \
  template EyeVertex<Real> transform_vertex<Real>(const DrawSetup<Real>&, const Vertex&); \
  template LitColors<Real> light<Real>(const DrawSetup<Real>&, const RVec4<Real>&,        \
                                       const RVec3<Real>&, const RVec4<Real>&);

GLC_INSTANTIATE_SHADING_INTERFACE(float)
GLC_INSTANTIATE_SHADING_INTERFACE(double)

}  // namespace glc
