// The spec's value of each built-in member at a draw (builtin_expected.h) against values derived
// by hand from OpenGL 2.1 sections 2.11.3, 2.14.1, 2.14.3 and GLSL 1.20 section 7.5.
#include <cmath>
#include <string>

#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "harness/builtins/builtin_expected.h"
#include "harness/builtins/builtin_members.h"
#include "scene/spec_check_test.h"

namespace glc {
namespace {

using test::kExact;
using Q = BuiltinQuantity;

constexpr double u = 1.0 / (1 << 24);

const BuiltinMember& member_named(const std::string& name) {
  for (const BuiltinMember& m : builtin_members())
    if (m.name == name) return m;
  FAIL("no member " << name);
  return builtin_members().front();
}

ExpectedMember expect(const std::string& name, const Draw& draw) {
  return expected_member(member_named(name), draw);
}

bool is_float(double x) {
  return static_cast<double>(static_cast<float>(x)) == x;
}

TEST_CASE("light 0's diffuse at a default draw is (1, 1, 1, 1), stored exactly",
          "[builtins][expected]") {
  const Draw draw;
  const ExpectedMember e = expect("gl_LightSource[0].diffuse", draw);
  REQUIRE(e.defined);
  // Table 6.10: light 0's DIFFUSE is (1, 1, 1, 1); a stored value has bound 0.
  GLC_CHECK_COLOR(e.value, Rgba(1, 1, 1, 1), 0.0, "6.2 Lighting: DIFFUSE (light 0)");
  GLC_CHECK_COLOR(e.bound, glm::dvec4(0.0), 0.0, "stored values come back bit for bit");
  CHECK(e.compared == 4);
  CHECK_FALSE(e.direction);
  CHECK_FALSE(e.derivation.empty());
}

TEST_CASE("lights 1 to 7 have a diffuse of (0, 0, 0, 1) at a default draw",
          "[builtins][expected]") {
  const Draw draw;
  for (int i = 1; i < kMaxLights; ++i) {
    const ExpectedMember e = expect("gl_LightSource[" + std::to_string(i) + "].diffuse", draw);
    INFO("light " << i);
    REQUIRE(e.defined);
    GLC_CHECK_COLOR(e.value, Rgba(0, 0, 0, 1), 0.0, "6.2 Lighting: DIFFUSE (lights 1-7)");
    GLC_CHECK_COLOR(e.bound, glm::dvec4(0.0), 0.0, "stored values have bound 0");
  }
}

TEST_CASE("a default light's position is (0, 0, 1, 0) and its half vector (0, 0, 1)",
          "[builtins][expected]") {
  const Draw draw;
  const ExpectedMember position = expect("gl_LightSource[0].position", draw);
  REQUIRE(position.defined);
  // Table 6.10: POSITION (0, 0, 1, 0), times the identity modelview at specification.
  GLC_CHECK_COLOR(position.value, glm::dvec4(0, 0, 1, 0), 0.0, "2.14.1 P_pli");
  // h_i = VP_pli + (0, 0, 1) = (0, 0, 2), compared as the unit direction (0, 0, 1).
  const ExpectedMember half = expect("gl_LightSource[0].halfVector", draw);
  REQUIRE(half.defined);
  GLC_CHECK_COLOR(glm::dvec4(glm::dvec3(half.value), 0), glm::dvec4(0, 0, 1, 0), kExact,
                  "2.14.1 h_i normalized");
  CHECK(half.direction);
  CHECK(half.compared == 3);
  CHECK(half.bound.x > 0);
}

TEST_CASE("a directional light's half vector bisects the light and +z", "[builtins][expected]") {
  Draw draw;
  draw.state.lights[2].position = {1, 0, 0, 0};
  // VP_pli = (1, 0, 0); h_i = (1, 0, 1), unit (1/sqrt 2, 0, 1/sqrt 2).
  const ExpectedMember half = expect("gl_LightSource[2].halfVector", draw);
  REQUIRE(half.defined);
  const double s = 1 / std::sqrt(2.0);
  GLC_CHECK_COLOR(glm::dvec4(glm::dvec3(half.value), 0), glm::dvec4(s, 0, s, 0), kExact,
                  "2.14.1 h_i normalized");
}

TEST_CASE("spotCosCutoff is cos(spotCutoff): -1 for 180, cos(45 deg) for 45",
          "[builtins][expected]") {
  Draw draw;
  draw.state.lights[3].spot_cutoff = 45;
  const ExpectedMember none = expect("gl_LightSource[0].spotCosCutoff", draw);
  REQUIRE(none.defined);
  GLC_CHECK_VALUE(none.value.x, -1.0, 0.0, "GLSL 1.20 7.5: cos(180 deg)");
  const ExpectedMember spot = expect("gl_LightSource[3].spotCosCutoff", draw);
  REQUIRE(spot.defined);
  GLC_CHECK_VALUE(spot.value.x, std::sqrt(0.5), kExact, "GLSL 1.20 7.5: cos(45 deg)");
  CHECK(spot.bound.x > 0);
  CHECK(spot.bound.x < 1e-5);
  const ExpectedMember cutoff = expect("gl_LightSource[3].spotCutoff", draw);
  GLC_CHECK_VALUE(cutoff.value.x, 45.0, 0.0, "c_rli as given");
  CHECK(cutoff.bound.x == 0);
}

TEST_CASE("a positional light's half vector is not defined", "[builtins][expected]") {
  Draw draw;
  draw.state.lights[0].position = {1, 2, 3, 1};
  const ExpectedMember half = expect("gl_LightSource[0].halfVector", draw);
  CHECK_FALSE(half.defined);
  CHECK_FALSE(half.derivation.empty());
  // The other lights stay directional.
  CHECK(expect("gl_LightSource[1].halfVector", draw).defined);
}

TEST_CASE("the local viewer makes a directional light's half vector undefined",
          "[builtins][expected]") {
  Draw draw;
  draw.state.light_model.local_viewer = true;
  for (int i = 0; i < kMaxLights; ++i) {
    INFO("light " << i);
    CHECK_FALSE(expect("gl_LightSource[" + std::to_string(i) + "].halfVector", draw).defined);
  }
}

TEST_CASE("a modelview that scales by 2 halves the normal matrix and gives gl_NormalScale 2",
          "[builtins][expected]") {
  Draw draw;
  draw.modelview = glm::scale(glm::dmat4(1.0), glm::dvec3(2.0));
  // GLSL 1.20 7.5: gl_NormalMatrix = transpose(inverse(M3)) = transpose((2 I)^-1) = 0.5 I.
  for (int c = 0; c < 3; ++c) {
    const ExpectedMember e = expect("gl_NormalMatrix[" + std::to_string(c) + "]", draw);
    REQUIRE(e.defined);
    glm::dvec4 column(0.0);
    column[c] = 0.5;
    INFO("column " << c);
    GLC_CHECK_COLOR(e.value, column, kExact, "2.11.3 / GLSL 7.5 normal matrix");
    CHECK(e.bound.w == 0);
  }
  // Spec 2.11.3: f = 1 / sqrt(m31^2 + m32^2 + m33^2) with m_ij the entries of M^-1 = 0.5 I, so
  // f = 1 / 0.5 = 2: the factor that takes n M^-1 = n / 2 back to unit length. (Mesa's
  // _ModelViewInvScaleEyespace, which gl_NormalScale reads, is the same 1 / sqrt(0.25) = 2.)
  const ExpectedMember f = expect("gl_NormalScale", draw);
  REQUIRE(f.defined);
  GLC_CHECK_VALUE(f.value.x, 2.0, kExact, "2.11.3 rescale factor f");
  CHECK(f.bound.x > 0);
  // The inverse of 2 I is 0.5 I.
  const ExpectedMember inverse = expect("gl_ModelViewMatrixInverse[1]", draw);
  REQUIRE(inverse.defined);
  GLC_CHECK_COLOR(inverse.value, glm::dvec4(0, 0.5, 0, 0), kExact, "GLSL 7.5 inverse");
}

TEST_CASE("a singular modelview leaves its inverses, the normal matrix and f undefined",
          "[builtins][expected]") {
  Draw draw;
  draw.modelview = glm::scale(glm::dmat4(1.0), glm::dvec3(0.0));
  for (int c = 0; c < 4; ++c) {
    const std::string column = "[" + std::to_string(c) + "]";
    INFO("column " << c);
    CHECK_FALSE(expect("gl_ModelViewMatrixInverse" + column, draw).defined);
    CHECK_FALSE(expect("gl_ModelViewProjectionMatrixInverse" + column, draw).defined);
    // The projection is still the identity, so its inverse is.
    CHECK(expect("gl_ProjectionMatrixInverse" + column, draw).defined);
    // The modelview itself is stored as given.
    CHECK(expect("gl_ModelViewMatrix" + column, draw).defined);
  }
  for (int c = 0; c < 3; ++c)
    CHECK_FALSE(expect("gl_NormalMatrix[" + std::to_string(c) + "]", draw).defined);
  const ExpectedMember f = expect("gl_NormalScale", draw);
  CHECK_FALSE(f.defined);
  CHECK_FALSE(f.derivation.empty());
}

TEST_CASE("a light product is the material's parameter times the light's", "[builtins][expected]") {
  Draw draw;
  draw.state.front_material.diffuse = {0.5, 0.25, 0.75, 1};
  draw.state.back_material.diffuse = {1, 0.5, 0.25, 0.5};
  draw.state.lights[4].diffuse = {0.5, 0.5, 0.125, 1};
  // GLSL 1.20 7.5: d_cm * d_cli, component by component.
  const ExpectedMember front = expect("gl_FrontLightProduct[4].diffuse", draw);
  REQUIRE(front.defined);
  GLC_CHECK_COLOR(front.value, glm::dvec4(0.25, 0.125, 0.09375, 1), 0.0, "GLSL 7.5 d_cm d_cli");
  const ExpectedMember back = expect("gl_BackLightProduct[4].diffuse", draw);
  REQUIRE(back.defined);
  GLC_CHECK_COLOR(back.value, glm::dvec4(0.5, 0.25, 0.03125, 0.5), 0.0, "GLSL 7.5 d_cm d_cli");
  // A product is computed, so it has a bound: one rounding allowed per component.
  for (int k = 0; k < 4; ++k) {
    CHECK(front.bound[k] >= u * front.value[k]);
    CHECK(front.bound[k] < 1e-6);
  }
  // Light 4's default specular is (0, 0, 0, 1): s_cm * s_cli = (0, 0, 0, 1) for the default
  // specular material (0, 0, 0, 1).
  GLC_CHECK_COLOR(expect("gl_FrontLightProduct[4].specular", draw).value, glm::dvec4(0, 0, 0, 1),
                  0.0, "GLSL 7.5 s_cm s_cli");
  // Light 0's ambient (0, 0, 0, 1) times the default a_cm (0.2, 0.2, 0.2, 1).
  GLC_CHECK_COLOR(expect("gl_FrontLightProduct[0].ambient", draw).value, glm::dvec4(0, 0, 0, 1),
                  0.0, "GLSL 7.5 a_cm a_cli");
}

TEST_CASE("sceneColor is the emission plus the ambient times the global ambient, rgb only",
          "[builtins][expected]") {
  Draw draw;
  draw.state.front_material.emission = {0.125, 0.25, 0, 1};
  draw.state.front_material.ambient = {0.5, 0.5, 0.5, 0.75};
  draw.state.light_model.ambient = {0.25, 0.5, 1, 1};
  // e_cm + a_cm * a_cs = (0.125 + 0.125, 0.25 + 0.25, 0 + 0.5).
  const ExpectedMember front = expect("gl_FrontLightModelProduct.sceneColor", draw);
  REQUIRE(front.defined);
  GLC_CHECK_COLOR(glm::dvec4(glm::dvec3(front.value), 0), glm::dvec4(0.25, 0.5, 0.5, 0), 0.0,
                  "GLSL 7.5 sceneColor");
  CHECK(front.compared == 3);
  // The back material is the default: (0, 0, 0) + (0.2, 0.2, 0.2) * (0.25, 0.5, 1).
  const ExpectedMember back = expect("gl_BackLightModelProduct.sceneColor", draw);
  REQUIRE(back.defined);
  const double a = static_cast<float>(0.2);
  GLC_CHECK_COLOR(glm::dvec4(glm::dvec3(back.value), 0), glm::dvec4(a * 0.25, a * 0.5, a, 0),
                  kExact, "GLSL 7.5 sceneColor");
  CHECK(back.compared == 3);
}

TEST_CASE("under colour material the tracked face's diffuse is the vertex colour",
          "[builtins][expected]") {
  Draw draw;
  draw.state.enable.color_material = true;
  draw.state.color_material.mode = ColorMaterialMode::diffuse;
  draw.state.color_material.face = Face::front;
  Vertex v;
  v.color = {0.25, 0.5, 0.75, 1};
  draw.vertices = {v, v, v};
  // Spec 2.14.3: GL_DIFFUSE of GL_FRONT tracks the current colour; the back keeps glMaterial's
  // (0.8, 0.8, 0.8, 1) and the front's other parameters keep theirs.
  GLC_CHECK_COLOR(expect("gl_FrontMaterial.diffuse", draw).value, v.color, 0.0,
                  "2.14.3 tracked d_cm");
  const double d = static_cast<float>(0.8);
  GLC_CHECK_COLOR(expect("gl_BackMaterial.diffuse", draw).value, glm::dvec4(d, d, d, 1), 0.0,
                  "2.14.3 untracked d_cm");
  const double a = static_cast<float>(0.2);
  GLC_CHECK_COLOR(expect("gl_FrontMaterial.ambient", draw).value, glm::dvec4(a, a, a, 1), 0.0,
                  "2.14.3 untracked a_cm");
  // The products follow the tracked material: d_cm * d_cl0 = colour * (1, 1, 1, 1).
  GLC_CHECK_COLOR(expect("gl_FrontLightProduct[0].diffuse", draw).value, v.color, 0.0,
                  "GLSL 7.5 tracked d_cm d_cli");
  GLC_CHECK_COLOR(expect("gl_BackLightProduct[0].diffuse", draw).value, glm::dvec4(d, d, d, 1), 0.0,
                  "GLSL 7.5 untracked d_cm d_cli");

  // Disabled, the front is glMaterial's again.
  draw.state.enable.color_material = false;
  GLC_CHECK_COLOR(expect("gl_FrontMaterial.diffuse", draw).value, glm::dvec4(d, d, d, 1), 0.0,
                  "2.14.3 without COLOR_MATERIAL");
}

TEST_CASE("a light's position is transformed by the modelview current at its specification",
          "[builtins][expected]") {
  Draw draw;
  // The draw's own modelview does not move the light.
  draw.modelview = glm::translate(glm::dmat4(1.0), glm::dvec3(10, 20, 30));
  Light& light = draw.state.lights[5];
  light.position = {1, 2, 3, 1};
  light.spot_direction = {1, 0, 0};
  light.eye_from_specification = glm::translate(glm::dmat4(1.0), glm::dvec3(0.5, -1, 2));
  // Spec 2.14.1: P = M (1, 2, 3, 1) = (1.5, 1, 5, 1); the spot direction by the upper 3x3 only.
  GLC_CHECK_COLOR(expect("gl_LightSource[5].position", draw).value, glm::dvec4(1.5, 1, 5, 1), 0.0,
                  "2.14.1 P_pli");
  GLC_CHECK_COLOR(expect("gl_LightSource[5].spotDirection", draw).value, glm::dvec4(1, 0, 0, 0),
                  0.0, "2.14.1 s_dli");
}

glm::dmat4 rotation() {
  return glm::rotate(glm::dmat4(1.0), glm::radians(30.0), glm::normalize(glm::dvec3(1, 2, 3)));
}

TEST_CASE("every member's bound is nonnegative, finite and covers the value's float rounding",
          "[builtins][expected]") {
  Draw identity;
  Draw rotated;
  rotated.modelview = glm::translate(rotation(), glm::dvec3(0.5, -1, 2));
  rotated.state.lights[0].eye_from_specification = rotated.modelview;
  rotated.state.lights[0].position = {1, 2, 3, 0};
  rotated.state.lights[1].spot_cutoff = 30;
  rotated.state.lights[1].spot_direction = {0.3, 0.4, -1};
  rotated.state.lights[1].eye_from_specification = rotation();
  Draw perspective = rotated;
  perspective.projection = glm::perspective(glm::radians(60.0), 1.5, 0.5, 20.0);
  perspective.state.front_material.ambient = {0.1, 0.3, 0.7, 0.9};
  perspective.state.light_model.ambient = {0.3, 0.3, 0.3, 1};
  const Draw* draws[] = {&identity, &rotated, &perspective};
  for (int d = 0; d < 3; ++d) {
    int defined = 0;
    for (const BuiltinMember& m : builtin_members()) {
      const ExpectedMember e = expected_member(m, *draws[d]);
      INFO("draw " << d << ", " << m.name << ": " << e.derivation);
      CHECK(!e.derivation.empty());
      if (!e.defined) continue;
      ++defined;
      CHECK((e.compared == 3 || e.compared == 4));
      for (int k = 0; k < 4; ++k) {
        INFO("component " << k << ": value " << e.value[k] << ", bound " << e.bound[k]);
        CHECK(std::isfinite(e.value[k]));
        CHECK(std::isfinite(e.bound[k]));
        CHECK(e.bound[k] >= 0);
        // A GL that returns the spec's value rounded to float must pass: the bound covers the
        // rounding wherever the value is not a float already (a stored value is, bound 0).
        if (k < std::min(m.components, e.compared) && !e.direction)
          CHECK((is_float(e.value[k]) ||
                 e.bound[k] >= std::abs(static_cast<float>(e.value[k]) - e.value[k])));
      }
    }
    // Every matrix here is invertible and every light directional: no member is undefined.
    CHECK(defined == 185);
  }
}

TEST_CASE("values the GL only stores have bound 0 at every draw", "[builtins][expected]") {
  Draw draw;
  draw.modelview = rotation();
  draw.projection = glm::perspective(glm::radians(60.0), 1.5, 0.5, 20.0);
  draw.state.lights[6].ambient = {0.1, 0.2, 0.3, 0.4};
  draw.state.lights[6].spot_exponent = 3.3;
  draw.state.front_material.shininess = 17.7;
  for (const BuiltinMember& m : builtin_members()) {
    switch (m.quantity) {
      case Q::modelview_matrix:
      case Q::projection_matrix:
      case Q::light_ambient:
      case Q::light_diffuse:
      case Q::light_specular:
      case Q::light_spot_exponent:
      case Q::light_spot_cutoff:
      case Q::light_constant_attenuation:
      case Q::light_linear_attenuation:
      case Q::light_quadratic_attenuation:
      case Q::light_model_ambient:
      case Q::material_emission:
      case Q::material_ambient:
      case Q::material_diffuse:
      case Q::material_specular:
      case Q::material_shininess: {
        const ExpectedMember e = expected_member(m, draw);
        INFO(m.name);
        REQUIRE(e.defined);
        GLC_CHECK_COLOR(e.bound, glm::dvec4(0.0), 0.0, "stored values have bound 0");
        for (int k = 0; k < 4; ++k) CHECK(is_float(e.value[k]));
        break;
      }
      default:
        break;
    }
  }
  // The values are the floats glLightf/glMaterialf were given.
  GLC_CHECK_VALUE(expect("gl_LightSource[6].spotExponent", draw).value.x, static_cast<double>(3.3f),
                  0.0, "s_rli as a float");
  GLC_CHECK_VALUE(expect("gl_FrontMaterial.shininess", draw).value.x, static_cast<double>(17.7f),
                  0.0, "s_rm as a float");
}

}  // namespace
}  // namespace glc
