#include "harness/grade/mistakes.h"

#include <catch2/catch.hpp>
#include <set>
#include <string>
#include <vector>

#include "harness/backends/test_scenes.h"

namespace glc {
namespace {

const Mistake& mistake(std::string_view name) {
  const Mistake* m = find_mistake(name);
  REQUIRE(m != nullptr);
  return *m;
}

TEST_CASE("the catalogue holds exactly the fifteen mistakes, in their documented order") {
  std::vector<std::string> names;
  for (const Mistake& m : mistake_catalogue()) names.emplace_back(m.name);
  CHECK(names == std::vector<std::string>{
                     "reflection_specular", "no_global_ambient", "no_light_ambient", "no_emission",
                     "unnormalized_interpolated_normal", "modelview_normal", "object_space_light",
                     "no_attenuation", "no_spot", "first_light_only", "all_lights_enabled",
                     "per_vertex_lighting", "specular_without_diffuse_gate", "one_sided",
                     "no_clamp"});
}

TEST_CASE("every mistake has feedback and exactly one way of being applied") {
  for (const Mistake& m : mistake_catalogue()) {
    INFO(m.name);
    CHECK_FALSE(m.feedback.empty());
    const int ways =
        (m.change_scene ? 1 : 0) + (m.reference.any() ? 1 : 0) + (m.per_vertex ? 1 : 0);
    CHECK(ways == 1);
  }
  CHECK(find_mistake("no_such_mistake") == nullptr);
}

TEST_CASE("scene mistakes change exactly the state the mistaken shader ignores") {
  Scene s = testing::lit_sphere_scene();
  Draw& d = s.draws[0];
  d.state.lights[3].enabled = false;
  d.state.light_model.ambient = {0.3, 0.2, 0.1, 1};
  d.state.front_material.emission = {0.1, 0.2, 0.3, 1};
  d.modelview = glm::dmat4(2.0);
  d.modelview[3][3] = 1;

  const Draw g = scene_with_mistake(s, mistake("no_global_ambient")).draws[0];
  CHECK(g.state.light_model.ambient == Rgba(0, 0, 0, 1));
  const Draw l = scene_with_mistake(s, mistake("no_light_ambient")).draws[0];
  for (const Light& light : l.state.lights) CHECK(light.ambient == Rgba(0, 0, 0, 1));
  const Draw e = scene_with_mistake(s, mistake("no_emission")).draws[0];
  CHECK(e.state.front_material.emission == Rgba(0, 0, 0, 1));
  const Draw a = scene_with_mistake(s, mistake("no_attenuation")).draws[0];
  for (const Light& light : a.state.lights) {
    CHECK(light.constant_attenuation == 1);
    CHECK(light.linear_attenuation == 0);
    CHECK(light.quadratic_attenuation == 0);
  }
  const Draw sp = scene_with_mistake(s, mistake("no_spot")).draws[0];
  for (const Light& light : sp.state.lights) CHECK(light.spot_cutoff == 180);
  const Draw first = scene_with_mistake(s, mistake("first_light_only")).draws[0];
  for (int i = 0; i < kMaxLights; ++i) CHECK(first.state.lights[i].enabled == (i == 0));
  const Draw all = scene_with_mistake(s, mistake("all_lights_enabled")).draws[0];
  for (const Light& light : all.state.lights) CHECK(light.enabled);
  CHECK_FALSE(scene_with_mistake(s, mistake("one_sided")).draws[0].state.light_model.two_side);
  CHECK(scene_with_mistake(s, mistake("reflection_specular")).draws[0].specular_model ==
        SpecularModel::reflection);
  // The light moves with the object: its position is transformed by the draw's modelview too.
  const Draw o = scene_with_mistake(s, mistake("object_space_light")).draws[0];
  CHECK(o.state.lights[1].eye_position() == d.modelview * d.state.lights[1].eye_position());
  // The scene itself is left as it was.
  CHECK(s.draws[0].state.light_model.ambient == Rgba(0.3, 0.2, 0.1, 1));
}

TEST_CASE("per_vertex_lighting renders a Phong reference's per-vertex variant") {
  const Mistake& gouraud = mistake("per_vertex_lighting");
  CHECK(backend_with_mistake("reference-phong", gouraud) == "reference");
  CHECK(backend_with_mistake("reference-phong-float", gouraud) == "reference-float");
  CHECK(backend_with_mistake("reference", gouraud) == "reference");
  CHECK(backend_with_mistake("reference-phong", mistake("no_spot")) == "reference-phong");
}

}  // namespace
}  // namespace glc
