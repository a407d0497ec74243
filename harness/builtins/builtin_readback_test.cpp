// The GL side of the probe (builtin_readback.h) on OSMesa llvmpipe: members the GL only stores,
// or transforms exactly, read back as the floats the replay sent, and the verdict on the whole
// readback finds nothing the recorded deviations do not explain.
#include <string>

#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "harness/builtins/builtin_check.h"
#include "harness/builtins/builtin_members.h"
#include "harness/builtins/builtin_readback.h"

namespace glc {
namespace {

std::size_t index_of(const std::string& name) {
  const std::optional<std::size_t> i = builtin_member_index(name);
  if (!i) FAIL("no member " << name);
  return *i;
}

// The scene's readback, or nullopt with a warning where OSMesa llvmpipe is not available; any
// other failure fails the test.
std::optional<BuiltinReadback> read_or_warn(const Scene& scene) {
  const ReadbackOrFailure r = read_builtin_state(scene);
  if (r.failure && r.failure->kind == RenderFailure::Kind::not_supported) {
    WARN("OSMesa llvmpipe not available: " << r.failure->message);
    return std::nullopt;
  }
  INFO((r.failure ? r.failure->message : std::string()));
  REQUIRE_FALSE(r.failure.has_value());
  REQUIRE(r.readback.has_value());
  return r.readback;
}

// A quarter turn about z, written out so that every product in its application is exact:
// (x, y, z) -> (-y, x, z).
glm::dmat4 quarter_turn_about_z() {
  glm::dmat4 m(1.0);
  m[0] = {0, 1, 0, 0};
  m[1] = {-1, 0, 0, 0};
  return m;
}

Vertex vertex_at(double x, double y) {
  Vertex v;
  v.position = {x, y, 0, 1};
  return v;
}

// Draw 0: a rotated modelview and a perspective projection, light 0 at (1, 2, 3, 0) specified
// under a quarter turn about z, front shininess 17. Draw 1: a modelview scaling by 2, light 3 a
// positional spotlight specified under a translation, other shininesses.
Scene probe_scene() {
  Scene scene;
  scene.draws.resize(2);
  Draw& d0 = scene.draws[0];
  d0.vertices = {vertex_at(-0.5, -0.5), vertex_at(0.5, -0.5), vertex_at(0, 0.5)};
  d0.modelview =
      glm::rotate(glm::dmat4(1.0), glm::radians(30.0), glm::normalize(glm::dvec3(1, 2, 3)));
  d0.projection = glm::perspective(glm::radians(60.0), 1.5, 0.5, 20.0);
  d0.state.enable.lighting = true;
  Light& l0 = d0.state.lights[0];
  l0.enabled = true;
  l0.position = {1, 2, 3, 0};
  l0.diffuse = {0.25, 0.5, 0.75, 1};
  l0.spot_direction = {1, 0, 0};
  l0.eye_from_specification = quarter_turn_about_z();
  d0.state.front_material.shininess = 17;

  Draw& d1 = scene.draws[1];
  d1 = d0;
  d1.modelview = glm::scale(glm::dmat4(1.0), glm::dvec3(2.0));
  d1.projection = glm::dmat4(1.0);
  Light& l3 = d1.state.lights[3];
  l3.enabled = true;
  l3.position = {4, -2, 0.5, 1};
  l3.spot_cutoff = 45;
  l3.eye_from_specification = glm::translate(glm::dmat4(1.0), glm::dvec3(1, 2, 3));
  d1.state.front_material.shininess = 33;
  d1.state.back_material.shininess = 5;
  return scene;
}

std::string texel_text(const BuiltinTexel& t) {
  return "(" + std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " + std::to_string(t[2]) +
         ", " + std::to_string(t[3]) + ")";
}

// The readback of `member` at `draw` equals `expected` exactly in its first `components`.
void check_exact(const BuiltinReadback& readback, std::size_t draw, const std::string& member,
                 const glm::vec4& expected, int components = 4) {
  const BuiltinTexel& got = readback.draws[draw][index_of(member)];
  INFO(member << " at draw " << draw << ": read " << texel_text(got) << ", the floats sent ("
              << expected.x << ", " << expected.y << ", " << expected.z << ", " << expected.w
              << ")");
  for (int k = 0; k < components; ++k) CHECK(got[static_cast<std::size_t>(k)] == expected[k]);
}

TEST_CASE("the probe reads back the floats the replay gave the GL", "[builtins][readback][mesa]") {
  const Scene scene = probe_scene();
  const std::optional<BuiltinReadback> read = read_or_warn(scene);
  if (!read) return;
  const BuiltinReadback& readback = *read;
  INFO("renderer " << readback.renderer << ", " << readback.version);
  CHECK(readback.renderer.find("llvmpipe") != std::string::npos);
  REQUIRE(readback.draws.size() == 2u);
  for (const auto& row : readback.draws) REQUIRE(row.size() == builtin_members().size());

  // Stored as given: light 0's diffuse, the shininesses (with the vec4's zero padding), the
  // matrices as glLoadMatrixf received them.
  for (std::size_t d = 0; d < 2; ++d) {
    check_exact(readback, d, "gl_LightSource[0].diffuse", {0.25f, 0.5f, 0.75f, 1.0f});
    const glm::mat4 modelview(scene.draws[d].modelview);
    const glm::mat4 projection(scene.draws[d].projection);
    for (int c = 0; c < 4; ++c) {
      check_exact(readback, d, "gl_ModelViewMatrix[" + std::to_string(c) + "]", modelview[c]);
      check_exact(readback, d, "gl_ProjectionMatrix[" + std::to_string(c) + "]", projection[c]);
    }
    // P_pli = R (1, 2, 3, 0) = (-2, 1, 3, 0) under the quarter turn, at both draws; the spot
    // direction (1, 0, 0) by its upper 3x3: (0, 1, 0). Spec 2.14.1.
    check_exact(readback, d, "gl_LightSource[0].position", {-2, 1, 3, 0});
    check_exact(readback, d, "gl_LightSource[0].spotDirection", {0, 1, 0, 0});
  }
  check_exact(readback, 0, "gl_FrontMaterial.shininess", {17, 0, 0, 0});
  check_exact(readback, 1, "gl_FrontMaterial.shininess", {33, 0, 0, 0});
  check_exact(readback, 1, "gl_BackMaterial.shininess", {5, 0, 0, 0});
  check_exact(readback, 1, "gl_LightSource[3].spotCutoff", {45, 0, 0, 0});
  // (4, -2, 0.5, 1) translated by (1, 2, 3): (5, 0, 3.5, 1).
  check_exact(readback, 1, "gl_LightSource[3].position", {5, 0, 3.5f, 1});
  // Spec 2.11.3: M = 2 I, M^-1 = 0.5 I, f = 1 / |(0, 0, 0.5)| = 2; the normal matrix 0.5 I.
  check_exact(readback, 1, "gl_NormalScale", {2, 0, 0, 0});
  check_exact(readback, 1, "gl_NormalMatrix[0]", {0.5f, 0, 0, 0}, 3);
  check_exact(readback, 1, "gl_NormalMatrix[2]", {0, 0, 0.5f, 0}, 3);
  // Light 1 keeps its defaults: black diffuse.
  check_exact(readback, 0, "gl_LightSource[1].diffuse", {0, 0, 0, 1});

  // The verdict on the whole readback: nothing the recorded deviations do not explain.
  const BuiltinCheck check = check_builtin_state(scene, readback);
  std::string report;
  for (const BuiltinMismatch& m : check.mismatches) report += "unexplained: " + m.text() + "\n";
  for (const BuiltinMismatch& m : check.known) report += "known: " + m.text() + "\n";
  for (const std::string& id : check.stale) report += "stale: " + id + "\n";
  INFO(report);
  CHECK(check.checked + check.undefined == 2 * 185);
  CHECK(check.mismatches.empty());
  // Every prediction of the records (a zero halfVector for lights 1 to 7, a clamped
  // spotCosCutoff for cutoff 180) is borne out on the Mesa they were measured on; a Mesa that
  // fixes one makes its record stale here.
  CHECK(check.stale.empty());
  CHECK_FALSE(check.known.empty());
  // Light 0 was given a position, so Mesa computed its halfVector: it must match.
  const BuiltinMemberStats& half0 = check.per_member[index_of("gl_LightSource[0].halfVector")];
  CHECK(half0.checked == 2);
  CHECK(half0.mismatches == 0);
  CHECK(half0.known == 0);
}

Scene color_material_scene(const std::vector<Rgba>& colors) {
  Scene scene;
  for (const Rgba& color : colors) {
    Draw d;
    d.state.enable.lighting = true;
    d.state.lights[0].enabled = true;
    d.state.enable.color_material = true;
    Vertex v = vertex_at(0, 0);
    v.color = color;
    d.vertices = {v, v, v};
    scene.draws.push_back(d);
  }
  return scene;
}

TEST_CASE("under colour material the probe reads the colour, or Mesa's recorded stale material",
          "[builtins][readback][mesa]") {
  // Draw 1 repeats draw 0's colour, which is where the record says Mesa keeps glMaterialfv's
  // values; draws 0 and 2 change the colour, so the material tracks it (spec 2.14.3).
  const Scene scene =
      color_material_scene({{1, 0.6, 0.2, 1}, {1, 0.6, 0.2, 1}, {0.5, 0.6, 0.2, 1}});
  const std::optional<BuiltinReadback> read = read_or_warn(scene);
  if (!read) return;
  const BuiltinReadback& readback = *read;
  REQUIRE(readback.draws.size() == 3u);
  // GL_AMBIENT_AND_DIFFUSE of both faces track the colour.
  for (const std::string face : {"gl_FrontMaterial.", "gl_BackMaterial."}) {
    check_exact(readback, 0, face + "diffuse", {1, 0.6f, 0.2f, 1});
    check_exact(readback, 0, face + "ambient", {1, 0.6f, 0.2f, 1});
    check_exact(readback, 2, face + "diffuse", {0.5f, 0.6f, 0.2f, 1});
  }
  const BuiltinCheck check = check_builtin_state(scene, readback);
  std::string report;
  for (const BuiltinMismatch& m : check.mismatches) report += "unexplained: " + m.text() + "\n";
  for (const BuiltinMismatch& m : check.known) report += "known: " + m.text() + "\n";
  for (const std::string& id : check.stale) report += "stale: " + id + "\n";
  INFO(report);
  CHECK(check.mismatches.empty());
  bool material_known = false;
  for (const BuiltinMismatch& m : check.known)
    if (m.deviation == "mesa-color-material-not-reapplied") {
      material_known = true;
      CHECK(m.draw == 1);
    }
  CHECK(material_known);
  CHECK(check.stale.empty());
}

TEST_CASE("a scene without draws reads back no rows", "[builtins][readback][mesa]") {
  const std::optional<BuiltinReadback> read = read_or_warn(Scene{});
  if (!read) return;
  CHECK(read->draws.empty());
  CHECK_FALSE(read->renderer.empty());
}

}  // namespace
}  // namespace glc
