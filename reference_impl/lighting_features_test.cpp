// The features summary (features.h) and the evaluation it selects: only what a draw uses runs.
#include <catch2/catch.hpp>

#include "reference_impl/lighting_test_scene.h"

namespace glc {
namespace {

TEST_CASE("features: lighting off summarizes no lights", "[lighting][features]") {
  Draw d;
  d.state.lights[0].enabled = true;
  const Features f = d.features();
  CHECK_FALSE(f.lighting);
  CHECK(f.enabled_lights == 0);
  CHECK(f.light_count() == 0);
}

TEST_CASE("features: spot, attenuation and positional bits per light", "[lighting][features]") {
  Draw d = test::dark_draw();
  FixedFunctionState& s = d.state;
  s.lights[1].enabled = true;  // positional, attenuated
  s.lights[1].position = {0, 0, 1, 1};
  s.lights[1].linear_attenuation = 0.5;
  s.lights[2].enabled = true;  // directional spotlight
  s.lights[2].spot_cutoff = 45;
  s.lights[3].enabled = true;  // directional: attenuation factors do not apply (spec 2.14.1)
  s.lights[3].constant_attenuation = 2;
  s.lights[4].spot_cutoff = 10;  // disabled: not summarized
  const Features f = d.features();
  CHECK(f.enabled_lights == 0b1111);
  CHECK(f.light_count() == 4);
  CHECK(f.positional_lights == 0b0010);
  CHECK(f.attenuated_lights == 0b0010);
  CHECK(f.spot_lights == 0b0100);
}

TEST_CASE("features: the light model and enables", "[lighting][features]") {
  Draw d = test::dark_draw();
  CHECK_FALSE(d.features().two_side);
  d.state.light_model.two_side = true;
  d.state.light_model.local_viewer = true;
  d.state.light_model.color_control = ColorControl::separate_specular_color;
  d.state.enable.color_material = true;
  d.specular_model = SpecularModel::reflection;
  const Features f = d.features();
  CHECK(f.two_side);
  CHECK(f.local_viewer);
  CHECK(f.separate_specular);
  CHECK(f.color_material);
  CHECK(f.reflection_specular);
}

TEST_CASE("features: a scene's features are the union of its draws'", "[lighting][features]") {
  Scene scene;
  scene.draws.push_back(test::dark_draw());
  scene.draws.push_back(test::dark_draw());
  scene.draws[1].state.lights[5].enabled = true;
  scene.draws[1].state.light_model.two_side = true;
  const Features f = scene.features();
  CHECK(f.enabled_lights == 0b100001);
  CHECK(f.two_side);
}

TEST_CASE("only enabled lights enter the loop", "[lighting][features]") {
  Draw d = test::dark_draw();
  d.state.lights[6].enabled = true;
  const DrawSetup<double> setup = make_draw_setup<double>(d);
  CHECK(setup.lighting.light_count == 2);
  CHECK(setup.lighting.lights[1].d_cli == glm::dvec3(0));  // light 6, dark as set
}

TEST_CASE("the evaluator is chosen from the features", "[lighting][features]") {
  Draw d = test::dark_draw();
  const auto one_sided = make_draw_setup<double>(d).lighting.evaluate;
  d.state.light_model.two_side = true;
  const auto two_sided = make_draw_setup<double>(d).lighting.evaluate;
  CHECK(one_sided != two_sided);
  d.state.lights[3].enabled = true;  // more lights: same evaluator, longer list
  CHECK(make_draw_setup<double>(d).lighting.evaluate == two_sided);
  d.state.enable.lighting = false;
  CHECK(make_draw_setup<double>(d).lighting.evaluate != two_sided);
}

}  // namespace
}  // namespace glc
