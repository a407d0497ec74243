// Colour material (spec 2.14.3) for every mode and face, and two-sided lighting (spec 2.14.1).
#include <catch2/catch.hpp>

#include "reference_impl/lighting_test_scene.h"

namespace glc {
namespace {

using test::kExact;

// White light along n = (0, 0, 1) with every light colour on, no scene ambient: n (.) VP = 1
// and n (.) h = 1, so each face's colour is e_cm + a_cm + d_cm + s_cm. The material puts each
// property where it can be told apart: e = (0.1, 0, 0), a = (0, 0.1, 0), d = (0, 0, 0.1),
// s = (0.1, 0.1, 0.1); so c = (0.2, 0.2, 0.2) before colour material.
Draw white_light_draw() {
  Draw d = test::dark_draw();
  Light& l = d.state.lights[0];
  l.ambient = l.diffuse = l.specular = {1, 1, 1, 1};
  for (Material* m : {&d.state.front_material, &d.state.back_material}) {
    m->emission = {0.1, 0, 0, 1};
    m->ambient = {0, 0.1, 0, 1};
    m->diffuse = {0, 0, 0.1, 1};
    m->specular = {0.1, 0.1, 0.1, 1};
    m->shininess = 1;
  }
  d.state.light_model.two_side = true;
  d.state.enable.color_material = true;
  return d;
}

const Rgba kCurrentColor(0.5, 0.25, 0.125, 0.75);

struct ModeCase {
  ColorMaterialMode mode;
  const char* name;
  Rgba expected;  // hand-derived: the property replaced by kCurrentColor
};

// e + a + d + s with one (two for ambient_and_diffuse) replaced by (0.5, 0.25, 0.125); alpha
// follows d_cm, so it is 0.75 exactly when the diffuse material is replaced.
const ModeCase kModes[] = {
    {ColorMaterialMode::emission, "emission", {0.6, 0.45, 0.325, 1}},
    {ColorMaterialMode::ambient, "ambient", {0.7, 0.35, 0.325, 1}},
    {ColorMaterialMode::diffuse, "diffuse", {0.7, 0.45, 0.225, 0.75}},
    {ColorMaterialMode::specular, "specular", {0.6, 0.35, 0.225, 1}},
    // (0.1 + 0.5 + 0.5 + 0.1, 0.25 + 0.25 + 0.1, 0.125 + 0.125 + 0.1): red clamps to 1.
    {ColorMaterialMode::ambient_and_diffuse, "ambient_and_diffuse", {1, 0.6, 0.35, 0.75}},
};

TEST_CASE("colour material: every mode and face", "[lighting][color_material]") {
  const Rgba untouched(0.2, 0.2, 0.2, 1);
  for (const ModeCase& m : kModes) {
    for (Face face : {Face::front, Face::back, Face::front_and_back}) {
      INFO("mode " << m.name << ", face " << static_cast<int>(face));
      Draw d = white_light_draw();
      d.state.color_material = {face, m.mode};
      const bool front = face != Face::back;
      const bool back = face != Face::front;
      // The front colour faces the light with n; the back colour with -n, so it is lit fully
      // when the normal points away from the light.
      const LitColors<double> facing = test::light_vertex(d, {0, 0, 0}, {0, 0, 1}, kCurrentColor);
      const LitColors<double> away = test::light_vertex(d, {0, 0, 0}, {0, 0, -1}, kCurrentColor);
      GLC_CHECK_COLOR(facing.front_primary, front ? m.expected : untouched, kExact,
                      "2.14.3 front material");
      GLC_CHECK_COLOR(away.back_primary, back ? m.expected : untouched, kExact,
                      "2.14.3 back material");
    }
  }
}

TEST_CASE("colour material disabled ignores the current colour", "[lighting][color_material]") {
  Draw d = white_light_draw();
  d.state.enable.color_material = false;
  GLC_CHECK_COLOR(test::light_vertex(d, {0, 0, 0}, {0, 0, 1}, kCurrentColor).front_primary,
                  Rgba(0.2, 0.2, 0.2, 1), kExact, "2.14.3");
}

TEST_CASE("two-sided lighting uses the back material and -n", "[lighting][two_side]") {
  Draw d = test::dark_draw();
  d.state.lights[0].diffuse = {1, 1, 1, 1};
  d.state.lights[0].ambient = {1, 1, 1, 1};
  d.state.front_material.diffuse = {0.8, 0, 0, 0.5};
  d.state.front_material.ambient = {0.1, 0, 0, 1};
  d.state.back_material.diffuse = {0, 0, 0.6, 0.25};
  d.state.back_material.ambient = {0, 0, 0.2, 1};
  d.state.light_model.two_side = true;
  // n = (0, 0, -1) faces away from the light along +z. Front: n (.) VP = 0, only the front
  // ambient (0.1, 0, 0), alpha 0.5. Back: -n (.) VP = 1, (0, 0, 0.2 + 0.6), alpha 0.25.
  const LitColors<double> lit = test::light_vertex(d, {0, 0, 0}, {0, 0, -1});
  GLC_CHECK_COLOR(lit.front_primary, Rgba(0.1, 0, 0, 0.5), kExact, "2.14.1 front");
  GLC_CHECK_COLOR(lit.back_primary, Rgba(0, 0, 0.8, 0.25), kExact,
                  "2.14.1 back: -n, back material");
  // One-sided: the back colour is the front colour (spec 2.14.1, the front colour for all).
  d.state.light_model.two_side = false;
  const LitColors<double> one_sided = test::light_vertex(d, {0, 0, 0}, {0, 0, -1});
  GLC_CHECK_COLOR(one_sided.back_primary, Rgba(0.1, 0, 0, 0.5), kExact,
                  "2.14.1 without two-sided lighting");
}

TEST_CASE("two-sided lighting with separate specular keeps both secondaries",
          "[lighting][two_side]") {
  Draw d = test::dark_draw();
  d.state.lights[0].specular = {1, 1, 1, 1};
  d.state.front_material.specular = {0.5, 0, 0, 1};
  d.state.back_material.specular = {0, 0.5, 0, 1};
  d.state.front_material.shininess = d.state.back_material.shininess = 1;
  d.state.light_model.two_side = true;
  d.state.light_model.color_control = ColorControl::separate_specular_color;
  // The front sees n = (0, 0, 1) and the back -n: only the front is lit, n (.) h = 1.
  const LitColors<double> lit = test::light_vertex(d, {0, 0, 0}, {0, 0, 1});
  GLC_CHECK_COLOR(lit.front_secondary, Rgba(0.5, 0, 0, 1), kExact, "2.14.1 c_sec front");
  GLC_CHECK_COLOR(lit.back_secondary, Rgba(0, 0, 0, 1), kExact, "2.14.1 c_sec back (f_i = 0)");
  const LitColors<double> flipped = test::light_vertex(d, {0, 0, 0}, {0, 0, -1});
  GLC_CHECK_COLOR(flipped.back_secondary, Rgba(0, 0.5, 0, 1), kExact, "2.14.1 c_sec back");
}

}  // namespace
}  // namespace glc
