// The modelled deviations (modelled_deviations.h) are not GL: each test derives the value the
// deviating formula gives, next to the spec's, so that a deviation changes exactly its own term
// and nothing without it.
#include "reference_impl/modelled_deviations.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "reference_impl/lighting_test_scene.h"

namespace glc {
namespace {

using test::dark_draw;

LitColors<double> light_with(const Draw& draw, const ModelledDeviations& deviations,
                             glm::dvec4 eye_position, glm::dvec3 eye_normal) {
  const DrawSetup<double> setup = make_draw_setup<double>(draw, {}, deviations);
  return light(setup, RVec4<double>(eye_position), eye_normal, RVec4<double>(1, 1, 1, 1));
}

// Specular only, shininess 0, from a directional light at (0.6, 0, 0.8) whose spot axis points
// back along it: PV . s = 1 >= cos 90, spot 1, n . VP_pli = 0.8 for n = (0, 0, 1).
Draw zero_shininess_spot() {
  Draw d = dark_draw();
  Light& l = d.state.lights[0];
  l.position = {0.6, 0, 0.8, 0};
  l.specular = {1, 1, 1, 1};
  l.spot_direction = {-0.6, 0, -0.8};
  l.spot_cutoff = 90;
  d.state.front_material.specular = {1, 1, 1, 1};
  d.state.front_material.shininess = 0;
  return d;
}

TEST_CASE("zero_shininess_lit: (n . VP)^(n . VP) for a spot light with shininess 0") {
  const glm::dvec4 V(0, 0, 0, 1);
  // Spec 2.14.1: f_i (n (.) h_i)^0 s_cm s_cli = 1.
  GLC_CHECK_COLOR(light_with(zero_shininess_spot(), {}, V, {0, 0, 1}).front_primary,
                  glm::dvec4(1, 1, 1, 1), 1e-12, "2.14.1");
  // Mesa's LIT on (0.8, 0.8, 0.8, 0.8): 0.8^0.8 = 0.83651 (float pow).
  const double mesa = std::pow(0.8f, 0.8f);
  const LitColors<double> c =
      light_with(zero_shininess_spot(), {.zero_shininess_lit = true}, V, {0, 0, 1});
  GLC_CHECK_COLOR(c.front_primary, glm::dvec4(mesa, mesa, mesa, 1), 1e-12, "Mesa LIT");
  CHECK(mesa == Approx(0.83651).margin(1e-5));
  // A nonzero shininess, or no spot and no attenuation, leaves the spec's term.
  Draw shiny = zero_shininess_spot();
  shiny.state.front_material.shininess = 1;
  GLC_CHECK_COLOR(light_with(shiny, {.zero_shininess_lit = true}, V, {0, 0, 1}).front_primary,
                  light_with(shiny, {}, V, {0, 0, 1}).front_primary, 0.0, "2.14.1");
  Draw plain = zero_shininess_spot();
  plain.state.lights[0].spot_cutoff = 180;
  GLC_CHECK_COLOR(light_with(plain, {.zero_shininess_lit = true}, V, {0, 0, 1}).front_primary,
                  glm::dvec4(1, 1, 1, 1), 1e-12, "2.14.1");
}

TEST_CASE("zero_shininess_lit: an infinite power outside the cone is NaN, flagged undefined") {
  // Outside the cone (spot 0), with a long normal n . VP = 800: 800^128 overflows float, and
  // Mesa's inf * 0 is NaN; the reference reports the colour as undefined.
  Draw d = zero_shininess_spot();
  d.state.lights[0].spot_direction = {0.6, 0, 0.8};  // PV . s = -1 < cos 90
  d.state.front_material.specular = {0, 0, 0, 1};    // even with no specular product
  const glm::dvec4 V(0, 0, 0, 1);
  CHECK_FALSE(light_with(d, {}, V, {0, 0, 1000}).undefined);
  CHECK(light_with(d, {.zero_shininess_lit = true}, V, {0, 0, 1000}).undefined);
}

TEST_CASE("zero_shininess_lit: n . VP just below 0 is undefined, as the spec's f_i is") {
  // n . VP_pli = 0 for n = (0.8, 0, -0.6) and VP = (0.6, 0, 0.8), so within 1e-5 of 0: a GL
  // may put it on either side, where Mesa's LIT gives 0 at or below 0 and (n . VP)^(n . VP),
  // which tends to 1, above. Both the spec's and the modelled colour are undefined; at
  // n . VP = -0.08 (n = (0.8, 0, -0.7)) both are defined.
  const glm::dvec4 V(0, 0, 0, 1);
  const glm::dvec3 tangent(0.8, 0, -0.6);
  for (const bool model : {false, true}) {
    INFO("zero_shininess_lit " << model);
    const ModelledDeviations flags{.zero_shininess_lit = model};
    CHECK(light_with(zero_shininess_spot(), flags, V, tangent).undefined);
    CHECK_FALSE(light_with(zero_shininess_spot(), flags, V, {0.8, 0, -0.7}).undefined);
  }
}

TEST_CASE("per_vertex_back_material: the back's light products take the front's green and blue") {
  // Two-sided, a directional light at +z with ambient 0.2 and diffuse 0.5, a global ambient of 0.1,
  // and a back face (eye normal -z, so the back normal +z: n . VP = 1). Spec 2.14.1 lights it
  // with the back material: e + a * a_cs + a * a_cl + d * d_cl. Under the model the two light
  // products read (back.r, front.g, front.b); the emission, a * a_cs and the alpha stay the
  // back's, and the front face is the spec's.
  Draw d = dark_draw();
  d.state.light_model.two_side = true;
  d.state.light_model.ambient = {0.1, 0.1, 0.1, 1};
  Light& l = d.state.lights[0];
  l.position = {0, 0, 1, 0};
  l.ambient = {0.2, 0.2, 0.2, 1};
  l.diffuse = {0.5, 0.5, 0.5, 1};
  d.state.front_material.ambient = {0.1, 0.2, 0.3, 1};
  d.state.front_material.diffuse = {0.1, 0.2, 0.3, 1};
  d.state.back_material.ambient = {0.7, 0.6, 0.5, 1};
  d.state.back_material.diffuse = {0.7, 0.6, 0.5, 0.25};
  d.state.back_material.emission = {0.01, 0.02, 0.03, 1};
  const glm::dvec4 V(0, 0, 0, 1);
  const glm::dvec3 n(0, 0, -1);
  const auto expect = [](glm::dvec3 e, glm::dvec3 a, glm::dvec3 products, double alpha) {
    return glm::dvec4(e + 0.1 * a + 0.7 * products, alpha);
  };
  const glm::dvec3 emission(0.01, 0.02, 0.03), back(0.7, 0.6, 0.5), mixed(0.7, 0.2, 0.3);
  GLC_CHECK_COLOR(light_with(d, {}, V, n).back_primary, expect(emission, back, back, 0.25), 1e-12,
                  "2.14.1");
  const LitColors<double> m = light_with(d, {.per_vertex_back_material = true}, V, n);
  GLC_CHECK_COLOR(m.back_primary, expect(emission, back, mixed, 0.25), 1e-12, "Mesa per vertex");
  GLC_CHECK_COLOR(m.front_primary, light_with(d, {}, V, n).front_primary, 0.0, "2.14.1");
}

TEST_CASE("vp_from_undivided_vertex: VP_pli from (x, y, z) of a vertex with w = 2") {
  // A positional light at (0, 0, 1), diffuse only; the vertex (1.6, 0, 0, 2) stands for
  // (0.8, 0, 0): n . VP = 1 / sqrt(1.64) = 0.78087 by the spec; undivided, from (1.6, 0, 0),
  // 1 / sqrt(3.56) = 0.52999.
  Draw d = dark_draw();
  d.state.lights[0].position = {0, 0, 1, 1};
  d.state.lights[0].diffuse = {1, 1, 1, 1};
  d.state.front_material.diffuse = {1, 1, 1, 1};
  const glm::dvec4 V(1.6, 0, 0, 2);
  const double spec = 1 / std::sqrt(1.64), mesa = 1 / std::sqrt(3.56);
  GLC_CHECK_COLOR(light_with(d, {}, V, {0, 0, 1}).front_primary, glm::dvec4(spec, spec, spec, 1),
                  1e-12, "2.14.1");
  GLC_CHECK_COLOR(light_with(d, {.vp_from_undivided_vertex = true}, V, {0, 0, 1}).front_primary,
                  glm::dvec4(mesa, mesa, mesa, 1), 1e-12, "Mesa VP");
}

TEST_CASE("strict_spot_cone: a vertex exactly on the cone's edge gets spot 0") {
  // Cutoff 0, the vertex straight below the light on the axis: PV . s = 1 = cos 0. Spec 2.14.1
  // lights it (>=); the strict test does not.
  Draw d = dark_draw();
  d.state.lights[0].position = {0, 0, 1, 1};
  d.state.lights[0].diffuse = {1, 1, 1, 1};
  d.state.lights[0].spot_cutoff = 0;
  d.state.front_material.diffuse = {1, 1, 1, 1};
  const glm::dvec4 V(0, 0, 0, 1);
  GLC_CHECK_COLOR(light_with(d, {}, V, {0, 0, 1}).front_primary, glm::dvec4(1, 1, 1, 1), 1e-12,
                  "2.14.1");
  GLC_CHECK_COLOR(light_with(d, {.strict_spot_cone = true}, V, {0, 0, 1}).front_primary,
                  glm::dvec4(0, 0, 0, 1), 0.0, "Mesa SLT");
}

}  // namespace
}  // namespace glc
