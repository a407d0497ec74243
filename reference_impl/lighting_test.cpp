// Each term of the lighting equation of spec 2.14.1 alone, against values derived by hand.
// The draws start dark (lighting_test_scene.h); every test switches on only its own term.
#include <cmath>

#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "reference_impl/lighting_test_scene.h"

namespace glc {
namespace {

using test::dark_draw;
using test::kExact;
using test::light_vertex;

const double kPi = 3.14159265358979323846;
double deg(double degrees) {
  return degrees * kPi / 180.0;
}

TEST_CASE("emission alone", "[lighting]") {
  Draw d = dark_draw();
  d.state.front_material.emission = {0.3, 0.6, 0.9, 1};
  d.state.front_material.diffuse = {0, 0, 0, 0.25};
  // c = e_cm; A is the diffuse material's alpha (spec 2.14.1).
  GLC_CHECK_COLOR(light_vertex(d, {0, 0, 0}, {0, 0, 1}).front_primary, Rgba(0.3, 0.6, 0.9, 0.25),
                  kExact, "2.14.1 e_cm, alpha of d_cm");
}

TEST_CASE("ambient alone: scene ambient and light ambient", "[lighting]") {
  Draw d = dark_draw();
  d.state.light_model.ambient = {0.1, 0.1, 0.1, 1};
  d.state.lights[0].ambient = {0.5, 0.4, 0.3, 1};
  d.state.front_material.ambient = {0.2, 0.4, 0.6, 1};
  // c = a_cm a_cs + a_cm a_cl0 = (0.02 + 0.10, 0.04 + 0.16, 0.06 + 0.18); the normal faces
  // away from the light, which changes nothing for ambient.
  const Rgba expected(0.12, 0.20, 0.24, 1);
  GLC_CHECK_COLOR(light_vertex(d, {0, 0, 0}, {0, 0, -1}).front_primary, expected, kExact,
                  "2.14.1 a_cm a_cs + a_cm a_cli");
}

TEST_CASE("Lambert at 0, 60, 90 and 120 degrees", "[lighting]") {
  Draw d = dark_draw();
  d.state.lights[0].diffuse = {1, 1, 1, 1};
  d.state.front_material.diffuse = {0.8, 0.8, 0.8, 1};
  // VP = (0, 0, 1); n at angle t from it: n (.) VP = max(cos t, 0) and c = 0.8 max(cos t, 0).
  const struct { double angle, expected; } cases[] = {{0, 0.8}, {60, 0.4}, {90, 0.0}, {120, 0.0}};
  for (const auto& c : cases) {
    INFO("angle " << c.angle);
    const glm::dvec3 n(0, std::sin(deg(c.angle)), std::cos(deg(c.angle)));
    const LitColors<double> lit = light_vertex(d, {0, 0, 0}, n);
    GLC_CHECK_COLOR(lit.front_primary, Rgba(c.expected, c.expected, c.expected, 1), kExact,
                    "2.14.1 (n (.) VP) d_cm d_cli");
  }
}

TEST_CASE("specular at shininess 1, 20, 128 and 0", "[lighting]") {
  Draw d = dark_draw();
  d.state.lights[0].specular = {1, 1, 1, 1};
  d.state.front_material.specular = {1, 1, 1, 1};
  // VP at 60 degrees from n = (0, 0, 1), infinite viewer: h = VP + (0, 0, 1) bisects them, at
  // 30 degrees from n, so n (.) h = cos 30 = sqrt(3)/2 and the term is (sqrt(3)/2)^s.
  d.state.lights[0].position = {0, std::sin(deg(60)), std::cos(deg(60)), 0};
  const double n_dot_h = std::sqrt(3.0) / 2;
  const struct {
    double shininess, expected;
  } cases[] = {{1, n_dot_h}, {20, std::pow(0.75, 10)}, {128, std::pow(0.75, 64)}, {0, 1.0}};
  for (const auto& c : cases) {
    INFO("shininess " << c.shininess);
    d.state.front_material.shininess = c.shininess;
    const LitColors<double> lit = light_vertex(d, {0, 0, 0}, {0, 0, 1});
    GLC_CHECK_COLOR(lit.front_primary, Rgba(c.expected, c.expected, c.expected, 1),
                    1e-12 * std::max(c.expected, 1e-8), "2.14.1 f_i (n (.) h)^s_rm s_cm s_cli");
    CHECK_FALSE(lit.undefined);
  }
}

TEST_CASE("specular is off when n (.) VP = 0, even at shininess 0", "[lighting]") {
  Draw d = dark_draw();
  d.state.lights[0].specular = {1, 1, 1, 1};
  d.state.front_material.specular = {1, 1, 1, 1};
  d.state.front_material.shininess = 0;
  // f_i = 0 when n (.) VP = 0 (spec 2.14.1): VP perpendicular to n, then behind it (at 90
  // and about 117 degrees). n . h is
  // positive in both, so without f_i the term would be 1 at shininess 0.
  // Exact coordinates: cos(pi/2) in floating point is 6e-17, not 0.
  for (const glm::dvec4 position : {glm::dvec4(0, 1, 0, 0), glm::dvec4(0, 1, -0.5, 0)}) {
    INFO("light direction " << test::str(position));
    d.state.lights[0].position = position;
    const LitColors<double> lit = light_vertex(d, {0, 0, 0}, {0, 0, 1});
    GLC_CHECK_COLOR(lit.front_primary, Rgba(0, 0, 0, 1), 0.0, "2.14.1 f_i = 0");
  }
}

TEST_CASE("0^0 in the specular term is flagged, defined as 1 and never NaN", "[lighting]") {
  Draw d = dark_draw();
  d.state.lights[0].specular = {1, 1, 1, 1};
  d.state.front_material.specular = {0.5, 0.5, 0.5, 1};
  d.state.front_material.shininess = 0;
  // VP = (0, 1, 0), n = (0, 1, -1)/sqrt 2: n (.) VP = 1/sqrt 2 > 0 but h = (0, 1, 1) is
  // perpendicular to n, so the term is 0^0, which the spec leaves undefined.
  d.state.lights[0].position = {0, 1, 0, 0};
  const double r = 1 / std::sqrt(2.0);
  const LitColors<double> lit = light_vertex(d, {0, 0, 0}, {0, r, -r});
  CHECK(lit.undefined);
  GLC_CHECK_COLOR(lit.front_primary, Rgba(0.5, 0.5, 0.5, 1), kExact, "2.14.1 0^0 := 1");
}

TEST_CASE("attenuation: constant, linear, quadratic and large factors", "[lighting]") {
  Draw d = dark_draw();
  Light& l = d.state.lights[0];
  l.diffuse = {1, 1, 1, 1};
  l.position = {0, 0, 5, 1};  // ||VP|| = 5 from the vertex at the origin, n = VP = (0, 0, 1)
  d.state.front_material.diffuse = {1, 1, 1, 1};
  const struct {
    double k0, k1, k2, expected;
  } cases[] = {{1, 0, 0, 1.0},
               {2, 0, 0, 0.5},
               {0, 1, 0, 0.2},
               {0, 0, 1, 0.04},
               {1, 2, 3, 1.0 / 86},  // 1 + 2 * 5 + 3 * 25
               {1e6, 1e6, 1e6, 1.0 / 31e6}};
  for (const auto& c : cases) {
    INFO("k = (" << c.k0 << ", " << c.k1 << ", " << c.k2 << ")");
    l.constant_attenuation = c.k0;
    l.linear_attenuation = c.k1;
    l.quadratic_attenuation = c.k2;
    const LitColors<double> lit = light_vertex(d, {0, 0, 0}, {0, 0, 1});
    GLC_CHECK_COLOR(lit.front_primary, Rgba(c.expected, c.expected, c.expected, 1),
                    1e-12 * c.expected, "2.14.1 att_i = 1/(k0 + k1 d + k2 d^2)");
  }
}

TEST_CASE("a directional light is not attenuated", "[lighting]") {
  Draw d = dark_draw();
  Light& l = d.state.lights[0];
  l.diffuse = {1, 1, 1, 1};
  l.position = {0, 0, 5, 0};
  l.constant_attenuation = 4;
  l.quadratic_attenuation = 2;
  d.state.front_material.diffuse = {1, 1, 1, 1};
  // att_i = 1 when P_pli's w = 0 (spec 2.14.1).
  GLC_CHECK_COLOR(light_vertex(d, {0, 0, 0}, {0, 0, 1}).front_primary, Rgba(1, 1, 1, 1), kExact,
                  "2.14.1 att_i = 1 for w = 0");
}

TEST_CASE("a positional light's direction varies over the surface", "[lighting]") {
  Draw d = dark_draw();
  d.state.lights[0].diffuse = {1, 1, 1, 1};
  d.state.lights[0].position = {0, 0, 4, 1};
  d.state.front_material.diffuse = {1, 1, 1, 1};
  // Vertex (3, 0, 0): VP = (-3, 0, 4)/5, n (.) VP = 0.8.
  GLC_CHECK_COLOR(light_vertex(d, {3, 0, 0}, {0, 0, 1}).front_primary, Rgba(0.8, 0.8, 0.8, 1),
                  kExact, "2.14.1 VP_pli");
}

TEST_CASE("light positions are in eye space as specified", "[lighting]") {
  Draw d = dark_draw();
  Light& l = d.state.lights[0];
  l.diffuse = {1, 1, 1, 1};
  d.state.front_material.diffuse = {1, 1, 1, 1};
  // Specified as (0, 0, 1, 0) under a 90-degree rotation about +y: in eye space (1, 0, 0, 0).
  l.eye_from_specification = glm::rotate(glm::dmat4(1.0), deg(90), {0, 1, 0});
  // The draw's own modelview does not move the light (spec 2.14.2: transformed when given).
  d.modelview = glm::rotate(glm::dmat4(1.0), deg(45), {1, 0, 0});
  GLC_CHECK_COLOR(light_vertex(d, {0, 0, 0}, {1, 0, 0}).front_primary, Rgba(1, 1, 1, 1), kExact,
                  "2.14.2 position transformed by the modelview at glLight time");
  GLC_CHECK_COLOR(light_vertex(d, {0, 0, 0}, {0, 0, 1}).front_primary, Rgba(0, 0, 0, 1), kExact,
                  "2.14.2");
}

TEST_CASE("local viewer against infinite viewer", "[lighting]") {
  Draw d = dark_draw();
  d.state.lights[0].specular = {1, 1, 1, 1};
  d.state.front_material.specular = {1, 1, 1, 1};
  d.state.front_material.shininess = 10;
  const glm::dvec3 V(0, 4, -3);  // the eye is 5 away along -V
  // Infinite viewer: h = (0, 0, 1) + (0, 0, 1), n (.) h = 1, term 1.
  GLC_CHECK_COLOR(light_vertex(d, V, {0, 0, 1}).front_primary, Rgba(1, 1, 1, 1), kExact,
                  "2.14.1 h = VP + (0, 0, 1)");
  // Local viewer: VP_e = -V/5 = (0, -0.8, 0.6), h = (0, -0.8, 1.6), n (.) h = 1.6/sqrt(3.2)
  // = 2/sqrt 5, and (2/sqrt 5)^10 = (4/5)^5 = 0.32768.
  d.state.light_model.local_viewer = true;
  GLC_CHECK_COLOR(light_vertex(d, V, {0, 0, 1}).front_primary, Rgba(0.32768, 0.32768, 0.32768, 1),
                  kExact, "2.14.1 h = VP + VP_e");
}

TEST_CASE("eight lights sum past 1 and clamp per channel", "[lighting]") {
  Draw d = dark_draw();
  for (Light& l : d.state.lights) {
    l.enabled = true;
    l.diffuse = {0.1, 0.05, 0.2, 1};
  }
  d.state.front_material.diffuse = {1, 1, 1, 0.5};
  // Sum over 8 lights: (0.8, 0.4, 1.6); clamped to [0, 1] (spec 2.14.6): (0.8, 0.4, 1).
  const LitColors<double> lit = light_vertex(d, {0, 0, 0}, {0, 0, 1});
  GLC_CHECK_COLOR(lit.front_primary, Rgba(0.8, 0.4, 1.0, 0.5), kExact, "2.14.1 sum, 2.14.6");
}

TEST_CASE("disabled lights contribute nothing", "[lighting]") {
  Draw d = dark_draw();
  d.state.lights[0].diffuse = {0.25, 0.25, 0.25, 1};
  d.state.lights[3].diffuse = {1, 1, 1, 1};  // not enabled
  d.state.front_material.diffuse = {1, 1, 1, 1};
  GLC_CHECK_COLOR(light_vertex(d, {0, 0, 0}, {0, 0, 1}).front_primary, Rgba(0.25, 0.25, 0.25, 1),
                  kExact, "2.14.1 sum over enabled lights");
  CHECK(make_draw_setup<double>(d).lighting.light_count == 1);
}

TEST_CASE("separate specular moves specular into the secondary colour", "[lighting]") {
  Draw d = dark_draw();
  d.state.lights[0].diffuse = {1, 1, 1, 1};
  d.state.lights[0].specular = {1, 1, 1, 1};
  d.state.front_material.diffuse = {0.5, 0.25, 0, 1};
  d.state.front_material.specular = {0, 0.5, 0.75, 1};
  d.state.front_material.shininess = 5;  // n (.) h = 1: the term is s_cm
  // Single colour: c_pri = diffuse + specular = (0.5, 0.75, 0.75), c_sec = (0, 0, 0, 1).
  const LitColors<double> single = light_vertex(d, {0, 0, 0}, {0, 0, 1});
  GLC_CHECK_COLOR(single.front_primary, Rgba(0.5, 0.75, 0.75, 1), kExact, "2.14.1");
  GLC_CHECK_COLOR(single.front_secondary, Rgba(0, 0, 0, 1), 0.0, "2.14.1 c_sec = 0, alpha 1");
  d.state.light_model.color_control = ColorControl::separate_specular_color;
  const LitColors<double> separate = light_vertex(d, {0, 0, 0}, {0, 0, 1});
  GLC_CHECK_COLOR(separate.front_primary, Rgba(0.5, 0.25, 0, 1), kExact, "2.14.1 c_pri");
  GLC_CHECK_COLOR(separate.front_secondary, Rgba(0, 0.5, 0.75, 1), kExact, "2.14.1 c_sec");
}

TEST_CASE("the reflection specular model uses R . V", "[lighting]") {
  Draw d = dark_draw();
  d.specular_model = SpecularModel::reflection;
  d.state.lights[0].specular = {1, 1, 1, 1};
  d.state.front_material.specular = {1, 1, 1, 1};
  // VP at 60 degrees from n = (0, 0, 1): R = 2 n (n . VP) - VP = (0, -sin 60, cos 60) and
  // R . (0, 0, 1) = 0.5, where the half vector gives cos 30.
  d.state.lights[0].position = {0, std::sin(deg(60)), std::cos(deg(60)), 0};
  for (double shininess : {1.0, 20.0}) {
    INFO("shininess " << shininess);
    d.state.front_material.shininess = shininess;
    const double e = std::pow(0.5, shininess);
    GLC_CHECK_COLOR(light_vertex(d, {0, 0, 0}, {0, 0, 1}).front_primary, Rgba(e, e, e, 1), 1e-12,
                    "Phong (R . V)^s, R = 2N(N . L) - L");
  }
}

TEST_CASE("lighting disabled passes the current colour through", "[lighting]") {
  Draw d = dark_draw();
  d.state.enable.lighting = false;
  const LitColors<double> lit = light_vertex(d, {0, 0, 0}, {0, 0, 1}, {0.1, 0.2, 0.3, 0.4});
  GLC_CHECK_COLOR(lit.front_primary, Rgba(0.1, 0.2, 0.3, 0.4), 0.0, "2.14 current colour");
  GLC_CHECK_COLOR(lit.back_primary, Rgba(0.1, 0.2, 0.3, 0.4), 0.0, "2.14 current colour");
  GLC_CHECK_COLOR(lit.front_secondary, Rgba(0, 0, 0, 1), 0.0, "6.2 CURRENT_SECONDARY_COLOR");
}

TEST_CASE("the default state lit by the default light 0 gives the textbook grey", "[defaults]") {
  // Spec 2.14.1 with every default but GL_LIGHTING and GL_LIGHT0 enabled, n = VP = (0,0,1):
  // c = a_cm a_cs + d_cm d_cl0 = 0.2 * 0.2 + 0.8 * 1 = 0.84; specular is 0 (s_cm = 0).
  Draw d;
  d.state.enable.lighting = true;
  d.state.lights[0].enabled = true;
  const LitColors<double> c = test::light_vertex(d, {0, 0, 0}, {0, 0, 1});
  GLC_CHECK_COLOR(c.front_primary, Rgba(0.84, 0.84, 0.84, 1), kExact, "2.14.1");
  CHECK_FALSE(c.undefined);
}

}  // namespace
}  // namespace glc
