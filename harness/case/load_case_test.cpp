// load_case() on small cases written inline: GL defaults, the format-to-Scene mapping, warnings.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>
#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "harness/backends/catalog.h"
#include "harness/case/load_case.h"

namespace {

// Writes `text` to a temporary case file and loads it.
glc::LoadedCase load_text(const std::string& text, const std::string& file = "inline.yaml") {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("glc_case_test." + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / file;
  std::ofstream(path) << text;
  return glc::load_case(path.string(), dir.string(), glc::backend_vocabulary());
}

std::string error_of(const std::string& text) {
  try {
    load_text(text);
  } catch (const glc::CaseError& e) {
    return std::to_string(e.line) + ":" + std::to_string(e.column) + ": " + e.message;
  }
  return "no error";
}

const char* kTriangle = R"(
draws:
  - vertices:
      - {position: [0, 0, 0]}
      - {position: [1, 0, 0]}
      - {position: [0, 1, 0]}
)";

}  // namespace

TEST_CASE("an omitted key takes GL's initial value (spec 6.2, tables 6.5-6.11)") {
  const glc::LoadedCase c = load_text(kTriangle);
  REQUIRE(c.scene.draws.size() == 1);
  const glc::Draw& d = c.scene.draws[0];
  CHECK(c.scene.width == 128);
  CHECK(c.scene.height == 128);
  CHECK(c.scene.clear_color == glc::Rgba{0, 0, 0, 0});  // spec table 6.21: COLOR_CLEAR_VALUE
  CHECK(d.primitive == glc::Primitive::triangles);
  CHECK(d.modelview == glm::dmat4{1.0});
  CHECK(d.projection == glm::dmat4{1.0});
  CHECK_FALSE(d.state.enable.lighting);
  CHECK_FALSE(d.state.enable.depth_test);
  for (const glc::Light& l : d.state.lights) CHECK_FALSE(l.enabled);
  // GL holds its state in floats: 0.8 is float(0.8) (gl_floats.h).
  CHECK(d.state.front_material.diffuse == glc::Rgba{0.8f, 0.8f, 0.8f, 1});
  CHECK(d.vertices[2].normal == glm::dvec3{0, 0, 1});
  CHECK(d.vertices[2].color == glc::Rgba{1, 1, 1, 1});
  CHECK(d.vertices[1].position == glm::dvec4{1, 0, 0, 1});
  CHECK(c.warnings.empty());
  CHECK_FALSE(c.expect.explicit_compare);
  CHECK_FALSE(c.expect.reference_only);
}

TEST_CASE("only listed lights are enabled; light 0 keeps its own defaults") {
  const glc::LoadedCase c = load_text(std::string(R"(
lights:
  - {index: 0}
  - {index: 3, diffuse: [0.5, 0.5, 0.5, 1], spot_cutoff: 45}
)") + kTriangle);
  const auto& lights = c.scene.draws[0].state.lights;
  CHECK(lights[0].enabled);
  CHECK(lights[0].diffuse == glc::Rgba{1, 1, 1, 1});
  CHECK(lights[0].specular == glc::Rgba{1, 1, 1, 1});
  CHECK_FALSE(lights[1].enabled);
  CHECK(lights[3].enabled);
  CHECK(lights[3].specular == glc::Rgba{0, 0, 0, 1});
  CHECK(lights[3].spot_cutoff == 45);
}

TEST_CASE("view lights take the view matrix, eye lights the identity") {
  const glc::LoadedCase c = load_text(std::string(R"(
view:
  look_at: {eye: [0, 0, 5], center: [0, 0, 0]}
lights:
  - {index: 0, position: [0, 0, 1, 1]}
  - {index: 1, position: [0, 0, 1, 1], space: eye}
)") + kTriangle);
  const glc::Draw& d = c.scene.draws[0];
  const glm::dmat4 view =
      glm::lookAt(glm::dvec3{0, 0, 5}, glm::dvec3{0, 0, 0}, glm::dvec3{0, 1, 0});
  CHECK(d.modelview == view);
  CHECK(d.state.lights[0].eye_from_specification == view);
  CHECK(d.state.lights[0].eye_position() == glm::dvec4{0, 0, -4, 1});
  CHECK(d.state.lights[1].eye_from_specification == glm::dmat4{1.0});
}

TEST_CASE("a draw's transform list post-multiplies the view, in order") {
  const glc::LoadedCase c = load_text(R"(
view: [{translate: [0, 0, -5]}]
draws:
  - mesh: {cube: {}}
    transform:
      - translate: [1, 0, 0]
      - rotate: {angle: 90, axis: [0, 0, 1]}
      - scale: [2, 2, 2]
)");
  glm::dmat4 expected = glm::translate(glm::dmat4{1.0}, glm::dvec3{0, 0, -5});
  expected = glm::translate(expected, glm::dvec3{1, 0, 0});
  expected = glm::rotate(expected, glm::radians(90.0), glm::dvec3{0, 0, 1});
  expected = glm::scale(expected, glm::dvec3{2, 2, 2});
  const glm::dmat4& m = c.scene.draws[0].modelview;
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) CHECK(m[col][row] == Approx(expected[col][row]));
  // Object (1, 0, 0): scaled to (2, 0, 0), rotated to (0, 2, 0), moved to (1, 2, -5).
  const glm::dvec4 p = m * glm::dvec4{1, 0, 0, 1};
  CHECK(p.x == Approx(1));
  CHECK(p.y == Approx(2));
  CHECK(p.z == Approx(-5));
}

TEST_CASE("perspective without aspect uses the framebuffer's width / height") {
  const glc::LoadedCase c = load_text(std::string(R"(
size: [200, 100]
projection: {perspective: {fovy: 90, near: 1, far: 10}}
)") + kTriangle);
  // As glLoadMatrixf receives it (gl_floats.h).
  const glm::dmat4 expected = glm::mat4(glm::perspective(glm::radians(90.0), 2.0, 1.0, 10.0));
  CHECK(c.scene.draws[0].projection == expected);
  CHECK(c.scene.draws[0].projection[0][0] == Approx(0.5));  // cot(45 degrees) / aspect
}

TEST_CASE("a projection matrix is read column-major, as glLoadMatrix takes it") {
  const glc::LoadedCase c = load_text(std::string(R"(
projection: {matrix: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  3, 4, 5, 1]}
)") + kTriangle);
  CHECK(c.scene.draws[0].projection[3] == glm::dvec4{3, 4, 5, 1});
}

TEST_CASE("material sets both faces; front and back override one") {
  const glc::LoadedCase c = load_text(std::string(R"(
material:
  diffuse: [1, 0, 0, 1]
  shininess: 10
  back: {diffuse: [0, 0, 1, 1]}
)") + kTriangle);
  const glc::FixedFunctionState& s = c.scene.draws[0].state;
  CHECK(s.front_material.diffuse == glc::Rgba{1, 0, 0, 1});
  CHECK(s.back_material.diffuse == glc::Rgba{0, 0, 1, 1});
  CHECK(s.back_material.shininess == 10);
}

TEST_CASE("a draw overrides state: mappings merge, lists replace") {
  const glc::LoadedCase c = load_text(R"(
material: {diffuse: [1, 0, 0, 1], shininess: 10}
enable: [lighting, depth_test]
lights: [{index: 0}, {index: 1}]
draws:
  - mesh: {grid: {n: 1}}
  - mesh: {grid: {n: 1}}
    material: {shininess: 64}
    enable: [lighting]
    lights: [{index: 2}]
    shade_model: flat
)");
  REQUIRE(c.scene.draws.size() == 2);
  const glc::FixedFunctionState& first = c.scene.draws[0].state;
  const glc::FixedFunctionState& second = c.scene.draws[1].state;
  CHECK(first.front_material.shininess == 10);
  CHECK(first.enable.depth_test);
  CHECK(first.shade_model == glc::ShadeModel::smooth);
  CHECK(second.front_material.shininess == 64);
  CHECK(second.front_material.diffuse == glc::Rgba{1, 0, 0, 1});
  CHECK(second.enable.lighting);
  CHECK_FALSE(second.enable.depth_test);
  CHECK_FALSE(second.lights[0].enabled);
  CHECK(second.lights[2].enabled);
  CHECK(second.shade_model == glc::ShadeModel::flat);
}

TEST_CASE("normal and colour carry over from vertex to vertex; color starts the draw") {
  const glc::LoadedCase c = load_text(R"(
draws:
  - color: [0, 1, 0, 1]
    primitive: triangle_fan
    vertices:
      - {position: [0, 0, 0]}
      - {position: [1, 0, 0], normal: [1, 0, 0], color: [1, 0, 0, 1]}
      - {position: [0, 1, 0, 2]}
)");
  const std::vector<glc::Vertex>& v = c.scene.draws[0].vertices;
  CHECK(c.scene.draws[0].primitive == glc::Primitive::triangle_fan);
  CHECK(v[0].color == glc::Rgba{0, 1, 0, 1});
  CHECK(v[0].normal == glm::dvec3{0, 0, 1});
  CHECK(v[2].color == glc::Rgba{1, 0, 0, 1});
  CHECK(v[2].normal == glm::dvec3{1, 0, 0});
  CHECK(v[2].position == glm::dvec4{0, 1, 0, 2});
}

TEST_CASE("a mesh becomes one draw per glBegin run, coloured by the draw's color") {
  const glc::LoadedCase c = load_text(R"(
draws:
  - mesh: {sphere: {slices: 8, stacks: 4}}
    color: [1, 0, 0, 1]
)");
  REQUIRE(c.scene.draws.size() == 4);
  CHECK(c.scene.draws[0].primitive == glc::Primitive::triangle_strip);
  CHECK(c.scene.draws[0].vertices.size() == 18);
  CHECK(c.scene.draws[3].vertices[5].color == glc::Rgba{1, 0, 0, 1});
}

TEST_CASE("leftover vertices warn (GL ignores them) but load") {
  const glc::LoadedCase c = load_text(R"(
draws:
  - vertices:
      - {position: [0, 0, 0]}
      - {position: [1, 0, 0]}
      - {position: [0, 1, 0]}
      - {position: [1, 1, 0]}
)");
  REQUIRE(c.warnings.size() == 1);
  CHECK(c.warnings[0].line == 4);
  CHECK(c.warnings[0].column == 7);
  CHECK(c.warnings[0].message ==
        "4 vertices for triangles: GL ignores the last 1 (triangles take 3 at a time)");
  CHECK(c.scene.draws[0].vertices.size() == 4);
}

TEST_CASE("too few vertices for a primitive warn that nothing is drawn") {
  const glc::LoadedCase c = load_text(R"(
draws:
  - primitive: quad_strip
    vertices: [{position: [0, 0, 0]}, {position: [1, 0, 0]}, {position: [0, 1, 0]}]
)");
  REQUIRE(c.warnings.size() == 1);
  CHECK(c.warnings[0].to_string().find(
            "warning: 3 vertices for quad_strip draw nothing (it needs at least 4)") !=
        std::string::npos);
}

TEST_CASE("the name is the path under the cases root; tags start with the folder") {
  const std::filesystem::path root =
      std::filesystem::temp_directory_path() / ("glc_case_root." + std::to_string(getpid()));
  std::filesystem::create_directories(root / "spot");
  const std::filesystem::path path = root / "spot" / "edge.yaml";
  std::ofstream(path) << "tags: [cone, spot, cone, edge, spot]\n" << kTriangle;
  const glc::LoadedCase c = glc::load_case(path.string(), root.string(), glc::backend_vocabulary());
  CHECK(c.name == "spot/edge");
  CHECK(c.scene.name == "spot/edge");
  CHECK(c.tags == std::vector<std::string>{"spot", "cone", "edge"});  // each once, in order
  CHECK(glc::load_case(path.string(), "/nonexistent", glc::backend_vocabulary()).name == "edge");
}

TEST_CASE("expect: comparisons, deviations and requirements are read") {
  const glc::LoadedCase c = load_text(std::string(R"(
expect:
  compare:
    - {actual: osmesa, threshold: 2}
    - {expected: reference-phong, actual: glsl-phong, edge: 0}
  known_deviations:
    - {backend: osmesa-softpipe, reason: r, evidence: e}
  require: [glsl-120]
)") + kTriangle);
  CHECK(c.expect.explicit_compare);
  REQUIRE(c.expect.compare.size() == 2);
  CHECK(c.expect.compare[0].expected == "reference");
  CHECK(c.expect.compare[0].threshold == 2);
  CHECK(c.expect.compare[0].edge == 1);
  CHECK(c.expect.compare[1].expected == "reference-phong");
  CHECK(c.expect.compare[1].edge == 0);
  CHECK(c.expect.known_deviations[0].backend == "osmesa-softpipe");
  CHECK(c.expect.require == std::vector<std::string>{"glsl-120"});
}

TEST_CASE("specular_model: reflection marks the case reference-only") {
  const glc::LoadedCase c = load_text(std::string(R"(
specular_model: reflection
expect:
  compare: [{expected: reference, actual: "glsl:a.vert,a.frag"}]
)") + kTriangle);
  CHECK(c.expect.reference_only);
  CHECK(c.scene.draws[0].specular_model == glc::SpecularModel::reflection);
  CHECK(error_of(std::string("specular_model: reflection\nexpect: {compare: [{actual: osmesa}]}") +
                 kTriangle) ==
        "2:29: backend 'osmesa' cannot render specular_model: reflection (GL uses the half "
        "vector, spec 2.14.1); compare reference backends or a user's shaders (glsl:VERT,FRAG)");
}

TEST_CASE("the YAML 1.2 core schema decides scalars, as editors' language servers do") {
  CHECK(error_of(std::string("light_model: {two_side: yes}") + kTriangle) ==
        "1:25: two_side must be true or false, got 'yes'");
  CHECK(error_of(std::string("material: {shininess: \"10\"}") + kTriangle) ==
        "1:23: shininess must be a number, got '10'");
  CHECK(load_text(std::string("material: {shininess: 0x10}") + kTriangle)
            .scene.draws[0]
            .state.front_material.shininess == 16);
}

TEST_CASE("lights listed without lighting enabled warn: GL ignores them") {
  const glc::LoadedCase unlit = load_text(std::string("lights: [{index: 0}]\n") + kTriangle);
  REQUIRE(unlit.warnings.size() == 1);
  CHECK(unlit.warnings[0].line == 1);
  CHECK(unlit.warnings[0].column == 9);
  CHECK(unlit.warnings[0].message ==
        "lights are listed but no draw enables lighting, so GL ignores them (add lighting to "
        "enable)");
  const glc::LoadedCase lit =
      load_text(std::string("lights: [{index: 0}]\nenable: [lighting]\n") + kTriangle);
  CHECK(lit.warnings.empty());
}

TEST_CASE("a list where a name is expected lists the names") {
  CHECK(error_of(std::string("shade_model: [flat]\n") + kTriangle) ==
        "1:14: shade_model must be a name, got a list (expected one of: smooth, flat)");
}

TEST_CASE("the scene holds what GL receives: values rounded to float, larger ones refused") {
  // 0.1 and 1e-46 are not floats: glMaterialfv gets float(0.1), and 0 (1e-46 is below the
  // smallest float denormal). The depth range goes through glDepthRange, which takes doubles.
  const glc::LoadedCase c = load_text(std::string(R"(
depth_range: [0.1, 1]
material: {diffuse: [0.1, 1e-46, 3.0e38, 1]}
lights: [{index: 0, position: [16777217, 0, 1, 0]}]
)") + kTriangle);
  const glc::Draw& d = c.scene.draws[0];
  CHECK(d.state.front_material.diffuse == glc::Rgba{0.1f, 0.0, 3.0e38f, 1});
  CHECK(d.state.front_material.diffuse.x != 0.1);
  CHECK(d.state.lights[0].position.x == 16777216.0);  // 2^24 + 1 is not a float
  CHECK(c.scene.depth_range_near == 0.1);
  // Past float range GL would get infinity, whose result spec 2.1.1 leaves unspecified; the
  // last is half a float step past the largest float, which rounds to infinity.
  for (const char* value : {"1e308", "-3.5e38", "340282356779733661637539395458142568448"}) {
    INFO(value);
    try {
      load_text(std::string("material: {diffuse: [") + value + ", 1, 1, 1]}\n" + kTriangle);
      FAIL("accepted " << value);
    } catch (const glc::CaseError& e) {
      CHECK(e.message.find("must fit in a float") != std::string::npos);
      CHECK(e.message.find("spec 2.1.1") != std::string::npos);
    }
  }
  CHECK_NOTHROW(
      load_text("material: {diffuse: [3.4028234e38, 1, 1, 1]}\n" + std::string(kTriangle)));
}
