// The coverage accounting: what counts as exercising a row (a value other than the GL default,
// where it takes effect), the boundary values found from the geometry in eye coordinates, the
// rows derived from the case key table, and the table over several cases.
#include <algorithm>
#include <set>

#include <yaml-cpp/yaml.h>
#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "harness/case/key_spec.h"
#include "harness/coverage/coverage_counts.h"
#include "harness/coverage/coverage_items.h"
#include "harness/coverage/coverage_table.h"

namespace glc {
namespace {

Vertex vertex(double x, double y, double z, glm::dvec3 normal = {0, 0, 1}) {
  Vertex v;
  v.position = {x, y, z, 1};
  v.normal = normal;
  return v;
}

// One lit triangle in z = 0, counter-clockwise, light 0 on at its defaults.
Scene lit_triangle() {
  Draw d;
  d.vertices = {vertex(-0.5, -0.5, 0), vertex(0.5, -0.5, 0), vertex(0, 0.5, 0)};
  d.state.enable.lighting = true;
  d.state.lights[0].enabled = true;
  Scene s;
  s.draws = {d};
  return s;
}

bool reached(const Scene& s, const std::string& id) {
  return count_coverage(s).reached(id);
}

std::set<std::string> item_ids(const std::vector<CoverageItem>& items) {
  std::set<std::string> ids;
  for (const CoverageItem& i : items) ids.insert(i.id);
  return ids;
}

TEST_CASE("a glLight parameter counts when set to a value other than its GL default") {
  Scene s = lit_triangle();
  CHECK(reached(s, "enable.light0"));
  CHECK(reached(s, "enable.lighting"));
  CHECK_FALSE(reached(s, "light.0.diffuse"));
  // Light 0's default diffuse is (1, 1, 1, 1) (spec table 6.10): setting it again is no use.
  s.draws[0].state.lights[0].diffuse = {1, 1, 1, 1};
  CHECK_FALSE(reached(s, "light.0.diffuse"));
  // The same value on light 1, whose default is (0, 0, 0, 1), is.
  s.draws[0].state.lights[1].enabled = true;
  s.draws[0].state.lights[1].diffuse = {1, 1, 1, 1};
  CHECK(reached(s, "light.1.diffuse"));
  CHECK(reached(s, "enable.light1"));
}

TEST_CASE("a parameter that does not take effect is not counted") {
  Scene s = lit_triangle();
  Light& l = s.draws[0].state.lights[0];
  l.spot_exponent = 10;      // cutoff 180: spot_i = 1 whatever the exponent (spec 2.14.1)
  l.linear_attenuation = 1;  // w = 0: att_i = 1 (spec 2.14.1)
  CHECK_FALSE(reached(s, "light.0.spot_exponent"));
  CHECK_FALSE(reached(s, "light.0.linear_attenuation"));
  CHECK(reached(s, "boundary.spot_cutoff_180_with_exponent"));
  CHECK(reached(s, "boundary.attenuation_directional"));
  l.spot_cutoff = 45;
  l.position = {0, 0, 1, 1};
  CHECK(reached(s, "light.0.spot_exponent"));
  CHECK(reached(s, "light.0.linear_attenuation"));
  // A disabled light's parameters change nothing.
  s.draws[0].state.lights[2].ambient = {1, 0, 0, 1};
  CHECK_FALSE(reached(s, "light.2.ambient"));
  // Nor does anything of lighting when lighting is off.
  s.draws[0].state.enable.lighting = false;
  CHECK_FALSE(reached(s, "light.0.spot_cutoff"));
  CHECK_FALSE(reached(s, "enable.light0"));
}

TEST_CASE("the back material counts only under two-sided lighting") {
  Scene s = lit_triangle();
  s.draws[0].state.back_material.emission = {0, 0, 1, 1};
  CHECK_FALSE(reached(s, "material.back.emission"));
  s.draws[0].state.light_model.two_side = true;
  CHECK(reached(s, "material.back.emission"));
  CHECK(reached(s, "light_model.two_side"));
}

TEST_CASE("a material parameter colour material replaces is not counted") {
  Scene s = lit_triangle();
  FixedFunctionState& st = s.draws[0].state;
  st.front_material.ambient = st.front_material.diffuse = {0.5, 0.1, 0.1, 1};
  CHECK(reached(s, "material.front.ambient"));
  CHECK(reached(s, "material.front.ambient_and_diffuse"));
  st.enable.color_material = true;  // ambient_and_diffuse on front_and_back by default
  CHECK_FALSE(reached(s, "material.front.ambient"));
  CHECK_FALSE(reached(s, "material.front.ambient_and_diffuse"));
  CHECK(reached(s, "color_material.front_and_back.ambient_and_diffuse"));
  st.color_material = {Face::back, ColorMaterialMode::emission};
  CHECK(reached(s, "material.front.ambient"));
  // The back material is not used by one-sided lighting: tracking it changes nothing shown.
  CHECK_FALSE(reached(s, "color_material.back.emission"));
  st.light_model.two_side = true;
  CHECK(reached(s, "color_material.back.emission"));
}

TEST_CASE("a vertex on the spot axis is found in eye coordinates") {
  Scene s = lit_triangle();
  Light& l = s.draws[0].state.lights[0];
  l.position = {0, 0, 1, 1};
  l.spot_direction = {0, 0, -1};
  l.spot_cutoff = 30;
  // The axis x = y = 0 meets z = 0 at the origin, inside the triangle but at none of its
  // vertices.
  CHECK_FALSE(reached(s, "boundary.vertex_on_spot_axis"));
  // Translated by (0.5, 0.5, 0), the modelview takes vertex (-0.5, -0.5, 0) to the origin, on
  // the axis; the light was specified under the identity, so it stays put.
  s.draws[0].modelview = glm::translate(glm::dmat4(1.0), glm::dvec3(0.5, 0.5, 0));
  CHECK(reached(s, "boundary.vertex_on_spot_axis"));
  // A 30 degree cone meets z = 0 at radius tan(30) = 0.57735: no vertex there.
  CHECK_FALSE(reached(s, "boundary.vertex_on_spot_cone"));
  s.draws[0].modelview = glm::dmat4(1.0);
  s.draws[0].vertices[1].position = {std::tan(30 * 3.14159265358979323846 / 180), 0, 0, 1};
  CHECK(reached(s, "boundary.vertex_on_spot_cone"));
}

TEST_CASE("a terminator crossing a primitive is found from n . VP at its vertices") {
  Scene s = lit_triangle();  // light 0 at (0, 0, 1, 0): n . VP = 1 at every vertex
  CHECK_FALSE(reached(s, "boundary.terminator_in_primitive"));
  CHECK_FALSE(reached(s, "boundary.n_dot_VP_zero_at_vertex"));
  s.draws[0].vertices[0].normal = {0, 0, -1};  // n . VP = -1 there: the sign changes inside
  CHECK(reached(s, "boundary.terminator_in_primitive"));
  s.draws[0].vertices[0].normal = {1, 0, 0};  // n . VP = 0 exactly at the vertex
  CHECK_FALSE(reached(s, "boundary.terminator_in_primitive"));
  CHECK(reached(s, "boundary.n_dot_VP_zero_at_vertex"));
  // The normal matrix (inverse transpose, spec 2.11.3) turns a normal as the modelview does:
  // rotated 180 degrees about y, every normal faces away from the light.
  s.draws[0].vertices[0].normal = {0, 0, 1};
  s.draws[0].modelview = glm::rotate(glm::dmat4(1.0), 3.14159265358979323846, glm::dvec3(0, 1, 0));
  CHECK_FALSE(reached(s, "boundary.terminator_in_primitive"));
}

TEST_CASE("a positional light at a vertex, and a back face under two-sided lighting") {
  Scene s = lit_triangle();
  s.draws[0].state.lights[0].position = {0, 0.5, 0, 1};
  CHECK(reached(s, "boundary.light_at_vertex"));
  CHECK_FALSE(reached(s, "boundary.back_face_two_side"));
  s.draws[0].state.light_model.two_side = true;
  CHECK_FALSE(reached(s, "boundary.back_face_two_side"));  // counter-clockwise: front
  s.draws[0].state.front_face = FrontFace::cw;
  CHECK(reached(s, "boundary.back_face_two_side"));
  CHECK(reached(s, "front_face.cw"));
  s.draws[0].state.enable.cull_face = true;  // culled (GL_BACK): not lit at all
  CHECK_FALSE(reached(s, "boundary.back_face_two_side"));
}

TEST_CASE("the rows come from the case key table: every light parameter of every light") {
  const std::set<std::string> ids = item_ids(coverage_items());
  const auto count = [&](const std::string& prefix) {
    return std::count_if(ids.begin(), ids.end(),
                         [&](const std::string& id) { return id.starts_with(prefix); });
  };
  CHECK(count("light.") == 10 * 8);
  CHECK(count("material.") == 6 * 2);
  CHECK(count("light_model.") == 4);
  CHECK(count("color_material.") == 5 * 3);
  CHECK(count("primitive.") == 6);
  CHECK(ids.count("enable.light7"));
  CHECK(ids.count("projection.frustum"));
  CHECK(ids.count("draws[].mesh.torus.primitive=quad_strip"));
  CHECK(ids.count("view[].rotate"));
  CHECK_FALSE(ids.count("shade_model.smooth"));  // the GL default is not a row
  CHECK(ids.count("shade_model.flat"));
}

TEST_CASE("a key added to the key table becomes a row that no scene reaches") {
  Spec spec = case_spec();
  for (Field& f : spec.fields)
    if (f.name == "lights") f.spec.element.at(0).fields.push_back({"spot_sharpness", {}, false});
  const std::set<std::string> ids = item_ids(coverage_items_of(spec));
  REQUIRE(ids.count("light.3.spot_sharpness"));
  Scene s = lit_triangle();
  for (Light& l : s.draws[0].state.lights) l.enabled = true;
  CHECK_FALSE(count_coverage(s).reached("light.3.spot_sharpness"));
}

TEST_CASE("every row count_coverage reaches is a row of the table") {
  Scene s = lit_triangle();
  FixedFunctionState& st = s.draws[0].state;
  st.light_model = {{0.1, 0.1, 0.1, 1}, true, true, ColorControl::separate_specular_color};
  for (Light& l : st.lights) {
    l = {true,
         {-0.1, 0, 0, 1},
         {2, 1, 1, 1},
         {1, 1, 1, 1},
         {0, 0.5, 0, 2},
         {0, -1, 0},
         128,
         90,
         0,
         0,
         1,
         glm::dmat4(1.0)};
  }
  st.front_material = st.back_material = {
      {0.5, 0.5, 0.5, 1}, {0.5, 0.5, 0.5, 1}, {1, 1, 1, 1}, {0.1, 0, 0, 1}, 128};
  st.enable = {true, true, true, true, true, true};
  st.color_material.face = Face::back;
  st.shade_model = ShadeModel::flat;
  st.front_face = FrontFace::cw;
  s.draws[0].vertices[0].normal = {0, 0, 0};
  const CoverageCounts counts = count_coverage(s);
  const std::set<std::string> ids = item_ids(coverage_items());
  for (const auto& [id, n] : counts.hits) {
    INFO(id);
    CHECK(ids.count(id));
  }
  CHECK(counts.hits.size() > 60);
}

TEST_CASE("the syntax rows follow the case's YAML tree, a documented default included") {
  const YAML::Node root = YAML::Load(
      "projection: {frustum: {left: -1, right: 1, bottom: -1, top: 1, near: 1, far: 3}}\n"
      "view: [{rotate: {angle: 30, axis: [0, 1, 0]}}]\n"
      "draws:\n  - mesh: {sphere: {radius: 1}}\n"
      "  - mesh: {cube: {primitive: triangles}}\n    transform: [{scale: [1, 2, 1]}]\n");
  const CoverageCounts c = count_syntax(root);
  CHECK(c.reached("projection.frustum"));
  CHECK_FALSE(c.reached("projection.ortho"));
  CHECK(c.reached("view[].rotate"));
  CHECK(c.reached("draws[].transform[].scale"));
  CHECK(c.reached("draws[].mesh.sphere.primitive=triangle_strip"));  // "default triangle_strip"
  CHECK(c.reached("draws[].mesh.cube.primitive=triangles"));
  CHECK_FALSE(c.reached("draws[].mesh.cube.primitive=quads"));
}

TEST_CASE("the table lists the cases that reach each row and counts the others") {
  const std::vector<CoverageItem> items = {{"a", "g", "row a", "2.14.1"},
                                           {"b", "g", "row b", "2.14.1"}};
  CoverageCounts one, two;
  one.hits["a"] = 2;
  two.hits["a"] = 1;
  two.hits["b"] = 0;
  const CoverageTable t = tabulate({{"one", one}, {"two", two}}, items);
  REQUIRE(t.rows.size() == 2);
  CHECK(t.rows[0].cases == std::vector<std::string>{"one", "two"});
  CHECK(t.rows[0].hits == 3);
  CHECK_FALSE(t.rows[1].reached());
  CHECK(t.unreached() == 1);
  CHECK(coverage_text(t).find("NOT REACHED") != std::string::npos);
  CHECK(coverage_text(t).find("2 rows, 1 reached, 1 not reached (in 2 cases)") !=
        std::string::npos);
  CHECK(coverage_json(t).find("\"unreached\": 1") != std::string::npos);
  CHECK(coverage_markdown(t).find("| row b | 2.14.1 | 0 | **NOT REACHED** |") != std::string::npos);
}

}  // namespace
}  // namespace glc
