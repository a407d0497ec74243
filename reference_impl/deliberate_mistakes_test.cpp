// The deliberate mistakes (deliberate_mistakes.h) are not GL: each test derives the value the
// mistaken formula gives, next to the spec's, so that a mistake changes exactly its own term.
#include "reference_impl/deliberate_mistakes.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "reference_impl/lighting_test_scene.h"
#include "reference_impl/render.h"
#include "reference_impl/vertex_stage.h"

namespace glc {
namespace {

using test::dark_draw;

LitColors<double> light_with(const Draw& draw, const DeliberateMistakes& mistakes,
                             glm::dvec3 eye_normal) {
  const DrawSetup<double> setup = make_draw_setup<double>(draw, mistakes);
  return light(setup, RVec4<double>(0, 0, 0, 1), eye_normal, RVec4<double>(1, 1, 1, 1));
}

// A light behind the surface: VP_pli = (0.8, 0, -0.6), n = (0, 0, 1), n . VP_pli = -0.6.
Draw light_from_behind() {
  Draw d = dark_draw();
  d.state.lights[0].position = {0.8, 0, -0.6, 0};
  d.state.lights[0].diffuse = d.state.lights[0].specular = {1, 1, 1, 1};
  d.state.light_model.ambient = {0.4, 0.4, 0.4, 1};
  d.state.front_material.ambient = {1, 1, 1, 1};
  d.state.front_material.diffuse = {0.5, 0.5, 0.5, 1};
  d.state.front_material.specular = {1, 1, 1, 1};
  d.state.front_material.shininess = 1;
  return d;
}

TEST_CASE("without mistakes a light behind the surface adds nothing (spec 2.14.1)") {
  // a_cm a_cs = 0.4; n (.) VP_pli = max(-0.6, 0) = 0, so no diffuse, and f_i = 0.
  const LitColors<double> c = light_with(light_from_behind(), {}, {0, 0, 1});
  GLC_CHECK_COLOR(c.front_primary, glm::dvec4(0.4, 0.4, 0.4, 1), 1e-12, "2.14.1");
}

TEST_CASE("no_clamp subtracts the diffuse term of a light behind the surface") {
  // 0.4 + (n . VP_pli) d_cm d_cli = 0.4 + (-0.6)(0.5) = 0.1; f_i still 0.
  const LitColors<double> c = light_with(light_from_behind(), {.no_clamp = true}, {0, 0, 1});
  GLC_CHECK_COLOR(c.front_primary, glm::dvec4(0.1, 0.1, 0.1, 1), 1e-12,
                  "2.14.1 with n . VP_pli unclamped");
}

TEST_CASE("specular_without_diffuse_gate adds the specular term where n . VP_pli <= 0") {
  // f_i = 1: h = VP_pli + (0, 0, 1) = (0.8, 0, 0.4), unit (0.8944, 0, 0.4472), n . h = 0.4472,
  // (n . h)^1 s_cm s_cli = 0.4472: 0.4 + 0.4472 = 0.8472.
  const LitColors<double> c =
      light_with(light_from_behind(), {.specular_without_diffuse_gate = true}, {0, 0, 1});
  const double n_dot_h = 0.4 / std::sqrt(0.8);
  GLC_CHECK_COLOR(c.front_primary, glm::dvec4(glm::dvec3(0.4 + n_dot_h), 1), 1e-12,
                  "2.14.1 with f_i = 1");
}

TEST_CASE("modelview_normal transforms the normal by M instead of the normal matrix") {
  // M = diag(2, 1, 1), n = (1, 1, 0): spec 2.11.3 n M^-1 = (0.5, 1, 0) -> (1, 2, 0)/sqrt(5)
  // under GL_NORMALIZE; M n = (2, 1, 0) -> (2, 1, 0)/sqrt(5).
  Draw d = dark_draw();
  d.modelview = glm::dmat4(1.0);
  d.modelview[0][0] = 2;
  d.state.enable.normalize = true;
  const Vertex v{{0, 0, 0, 1}, {1, 1, 0}, {1, 1, 1, 1}};
  const double s = std::sqrt(5.0);
  const EyeVertex<double> gl = transform_vertex(make_draw_setup<double>(d), v);
  GLC_CHECK_COLOR(glm::dvec4(gl.eye_normal, 0), glm::dvec4(1 / s, 2 / s, 0, 0), 1e-12, "2.11.3");
  const EyeVertex<double> mistaken =
      transform_vertex(make_draw_setup<double>(d, {.modelview_normal = true}), v);
  GLC_CHECK_COLOR(glm::dvec4(mistaken.eye_normal, 0), glm::dvec4(2 / s, 1 / s, 0, 0), 1e-12,
                  "2.11.3 with M in place of M^-1 transposed");
}

// A square whose normals tilt from (0.6, 0, 0.8) on the left to (-0.6, 0, 0.8) on the right,
// lit head-on with d_cm d_cli = 1 and nothing else, shaded per fragment.
Scene tilted_normal_square() {
  Scene s;
  s.width = s.height = 16;
  Draw d = dark_draw();
  d.state.lights[0].diffuse = {1, 1, 1, 1};
  d.state.front_material.diffuse = {1, 1, 1, 1};
  d.primitive = Primitive::triangle_strip;
  const double x[4] = {-1, 1, -1, 1}, y[4] = {-1, -1, 1, 1};
  for (int i = 0; i < 4; ++i)
    d.vertices.push_back(Vertex{{x[i], y[i], 0, 1}, {-0.6 * x[i], 0, 0.8}, {1, 1, 1, 1}});
  s.draws.push_back(d);
  return s;
}

TEST_CASE("unnormalized_interpolated_normal lights a fragment with the shortened normal") {
  // Pixel 7's centre is at x = -0.0625: the interpolated normal is (0.0375, 0, 0.8). Renormalized
  // n . VP_pli = 0.8 / 0.80088 = 0.99890 -> 255; as interpolated 0.8 -> 204.
  RenderOptions options;
  options.shading = Shading::phong;
  const Image gl = render(tilted_normal_square(), options);
  options.mistakes.unnormalized_interpolated_normal = true;
  const Image mistaken = render(tilted_normal_square(), options);
  GLC_CHECK_VALUE(gl.pixel(7, 8)[0], 255, 0, "2.14.1, per fragment, n renormalized");
  GLC_CHECK_VALUE(mistaken.pixel(7, 8)[0], 204, 0, "2.14.1, per fragment, n not renormalized");
}

TEST_CASE("no deliberate mistake is the default") {
  CHECK_FALSE(DeliberateMistakes{}.any());
  CHECK_FALSE(RenderOptions{}.mistakes.any());
  const Image a = render(tilted_normal_square());
  RenderOptions explicit_none;
  explicit_none.mistakes = DeliberateMistakes{};
  CHECK(a.rgba8 == render(tilted_normal_square(), explicit_none).rgba8);
}

}  // namespace
}  // namespace glc
