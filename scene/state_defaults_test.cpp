// Every fixed-function default against the OpenGL 2.1 specification: the lighting parameters
// of section 2.14.1 and the state tables of section 6.2 (named here by their titles: Current
// Values, Transformation, Coloring, Lighting, Rasterization, Pixel Operations), and the glLight,
// glMaterial, glLightModel, glColorMaterial reference pages.
#include <catch2/catch.hpp>

#include "scene/scene.h"
#include "scene/spec_check_test.h"

namespace glc {
namespace {

using test::kExact;

TEST_CASE("light 0 defaults match the spec", "[defaults]") {
  const FixedFunctionState s;
  const Light& l = s.lights[0];
  CHECK_FALSE(l.enabled);
  GLC_CHECK_COLOR(l.ambient, Rgba(0, 0, 0, 1), 0.0, "6.2 Lighting: AMBIENT");
  GLC_CHECK_COLOR(l.diffuse, Rgba(1, 1, 1, 1), 0.0, "6.2 Lighting: DIFFUSE (light 0)");
  GLC_CHECK_COLOR(l.specular, Rgba(1, 1, 1, 1), 0.0, "6.2 Lighting: SPECULAR (light 0)");
}

TEST_CASE("lights 1 to 7 default to black diffuse and specular", "[defaults]") {
  const FixedFunctionState s;
  for (int i = 1; i < kMaxLights; ++i) {
    INFO("GL_LIGHT" << i);
    const Light& l = s.lights[i];
    CHECK_FALSE(l.enabled);
    GLC_CHECK_COLOR(l.ambient, Rgba(0, 0, 0, 1), 0.0, "6.2 Lighting: AMBIENT");
    GLC_CHECK_COLOR(l.diffuse, Rgba(0, 0, 0, 1), 0.0, "6.2 Lighting: DIFFUSE (lights 1-7)");
    GLC_CHECK_COLOR(l.specular, Rgba(0, 0, 0, 1), 0.0, "6.2 Lighting: SPECULAR (lights 1-7)");
  }
}

TEST_CASE("every light's geometry defaults match the spec", "[defaults]") {
  const FixedFunctionState s;
  for (int i = 0; i < kMaxLights; ++i) {
    INFO("GL_LIGHT" << i);
    const Light& l = s.lights[i];
    GLC_CHECK_COLOR(l.position, glm::dvec4(0, 0, 1, 0), 0.0, "6.2 Lighting: POSITION");
    GLC_CHECK_COLOR(glm::dvec4(l.spot_direction, 0), glm::dvec4(0, 0, -1, 0), 0.0,
                    "6.2 Lighting: SPOT_DIRECTION");
    GLC_CHECK_VALUE(l.spot_exponent, 0.0, 0.0, "6.2 Lighting: SPOT_EXPONENT");
    GLC_CHECK_VALUE(l.spot_cutoff, 180.0, 0.0, "6.2 Lighting: SPOT_CUTOFF");
    GLC_CHECK_VALUE(l.constant_attenuation, 1.0, 0.0, "6.2 Lighting: CONSTANT_ATTENUATION");
    GLC_CHECK_VALUE(l.linear_attenuation, 0.0, 0.0, "6.2 Lighting: LINEAR_ATTENUATION");
    GLC_CHECK_VALUE(l.quadratic_attenuation, 0.0, 0.0, "6.2 Lighting: QUADRATIC_ATTENUATION");
    CHECK(l.eye_from_specification == glm::dmat4(1.0));
    CHECK_FALSE(l.positional());
  }
}

TEST_CASE("both materials default to the spec's values", "[defaults]") {
  const FixedFunctionState s;
  for (const Material* m : {&s.front_material, &s.back_material}) {
    GLC_CHECK_COLOR(m->ambient, Rgba(0.2, 0.2, 0.2, 1), 0.0, "6.2 Lighting: AMBIENT");
    GLC_CHECK_COLOR(m->diffuse, Rgba(0.8, 0.8, 0.8, 1), 0.0, "6.2 Lighting: DIFFUSE");
    GLC_CHECK_COLOR(m->specular, Rgba(0, 0, 0, 1), 0.0, "6.2 Lighting: SPECULAR");
    GLC_CHECK_COLOR(m->emission, Rgba(0, 0, 0, 1), 0.0, "6.2 Lighting: EMISSION");
    GLC_CHECK_VALUE(m->shininess, 0.0, 0.0, "6.2 Lighting: SHININESS");
  }
}

TEST_CASE("light model defaults match the spec", "[defaults]") {
  const FixedFunctionState s;
  GLC_CHECK_COLOR(s.light_model.ambient, Rgba(0.2, 0.2, 0.2, 1), 0.0,
                  "6.2 Lighting: LIGHT_MODEL_AMBIENT");
  CHECK_FALSE(s.light_model.local_viewer);
  CHECK_FALSE(s.light_model.two_side);
  CHECK(s.light_model.color_control == ColorControl::single_color);
}

TEST_CASE("colour material, enables, shading and facing default to the spec's values",
          "[defaults]") {
  const FixedFunctionState s;
  CHECK(s.color_material.face == Face::front_and_back);                    // 6.2 Lighting
  CHECK(s.color_material.mode == ColorMaterialMode::ambient_and_diffuse);  // 6.2 Lighting
  CHECK_FALSE(s.enable.lighting);                                          // 6.2 Lighting: LIGHTING
  CHECK_FALSE(s.enable.color_material);        // 6.2 Lighting: COLOR_MATERIAL
  CHECK_FALSE(s.enable.normalize);             // 6.2 Transformation: NORMALIZE
  CHECK_FALSE(s.enable.rescale_normal);        // 6.2 Transformation: RESCALE_NORMAL
  CHECK_FALSE(s.enable.cull_face);             // 6.2 Rasterization: CULL_FACE
  CHECK_FALSE(s.enable.depth_test);            // 6.2 Pixel Operations: DEPTH_TEST
  CHECK(s.shade_model == ShadeModel::smooth);  // 6.2 Coloring: SHADE_MODEL
  CHECK(s.front_face == FrontFace::ccw);       // 6.2 Rasterization: FRONT_FACE
  CHECK(s.cull_face == Face::back);            // 6.2 Rasterization: CULL_FACE_MODE
}

TEST_CASE("a vertex's current normal and colour default to the spec's values", "[defaults]") {
  const Vertex v;
  GLC_CHECK_COLOR(glm::dvec4(v.normal, 0), glm::dvec4(0, 0, 1, 0), 0.0,
                  "6.2 Current Values: CURRENT_NORMAL");
  GLC_CHECK_COLOR(v.color, Rgba(1, 1, 1, 1), 0.0, "6.2 Current Values: CURRENT_COLOR");
  GLC_CHECK_COLOR(v.position, glm::dvec4(0, 0, 0, 1), 0.0, "2.7: w defaults to 1");
}

}  // namespace
}  // namespace glc

TEST_CASE("a draw is lit with GL's own specular term unless a case asks otherwise") {
  CHECK(glc::Draw{}.specular_model == glc::SpecularModel::half_vector);  // spec 2.14.1, n . h
  CHECK_FALSE(glc::Draw{}.features().reflection_specular);
}
