// The probe's verdict (builtin_check.h) on fake readbacks: a GL that returns the spec's values
// rounded to float, and the same GL with planted errors.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "harness/builtins/builtin_check.h"
#include "harness/builtins/builtin_expected.h"
#include "harness/builtins/builtin_members.h"

namespace glc {
namespace {

std::size_t index_of(const std::string& name) {
  const std::optional<std::size_t> i = builtin_member_index(name);
  if (!i) FAIL("no member " << name);
  return *i;
}

// A GL that gives the spec's value rounded to float for every member the spec defines, and
// zeros where it defines none.
BuiltinReadback spec_readback(const Scene& scene) {
  BuiltinReadback readback;
  readback.renderer = "fake";
  for (const Draw& draw : scene.draws) {
    std::vector<BuiltinTexel> row;
    for (const BuiltinMember& m : builtin_members()) {
      const ExpectedMember e = expected_member(m, draw);
      BuiltinTexel t{};
      if (e.defined)
        for (int k = 0; k < 4; ++k) t[static_cast<std::size_t>(k)] = static_cast<float>(e.value[k]);
      row.push_back(t);
    }
    readback.draws.push_back(std::move(row));
  }
  return readback;
}

// Draw 0 at the GL defaults; draw 1 with a rotated, translated modelview, a perspective
// projection, light 0 moved to (1, 2, 3, 0) under that modelview, light 1 a positional
// spotlight and materials off their defaults.
Scene two_draw_scene() {
  Scene scene;
  scene.draws.resize(2);
  Draw& d = scene.draws[1];
  d.modelview = glm::translate(
      glm::rotate(glm::dmat4(1.0), glm::radians(30.0), glm::normalize(glm::dvec3(1, 2, 3))),
      glm::dvec3(0.5, -1, -4));
  d.projection = glm::perspective(glm::radians(60.0), 1.5, 0.5, 20.0);
  d.state.enable.lighting = true;
  Light& l0 = d.state.lights[0];
  l0.enabled = true;
  l0.position = {1, 2, 3, 0};
  l0.diffuse = {0.25, 0.5, 0.75, 1};
  l0.eye_from_specification = d.modelview;
  Light& l1 = d.state.lights[1];
  l1.enabled = true;
  l1.position = {-1, 4, 2, 1};
  l1.spot_cutoff = 40;
  l1.spot_exponent = 3;
  l1.spot_direction = {0.1, -0.7, -0.3};
  l1.specular = {0.3, 0.6, 0.9, 1};
  l1.eye_from_specification = d.modelview;
  d.state.front_material.diffuse = {0.9, 0.7, 0.1, 1};
  d.state.front_material.specular = {0.4, 0.4, 0.4, 1};
  d.state.front_material.shininess = 17;
  d.state.back_material.emission = {0.05, 0.1, 0.15, 1};
  d.state.light_model.ambient = {0.3, 0.1, 0.2, 1};
  return scene;
}

// Every light off its initial position and no light with cutoff 180: no record applies.
Scene scene_no_deviation_concerns(int draws) {
  Scene scene;
  scene.draws.resize(static_cast<std::size_t>(draws));
  for (Draw& d : scene.draws)
    for (Light& l : d.state.lights) {
      l.position = {0, 1, 1, 0};
      l.spot_cutoff = 90;
    }
  return scene;
}

std::string mismatch_list(const BuiltinCheck& check) {
  std::string s;
  for (const BuiltinMismatch& m : check.mismatches) s += "unexplained: " + m.text() + "\n";
  for (const BuiltinMismatch& m : check.known) s += "known: " + m.text() + "\n";
  for (const std::string& id : check.stale) s += "stale: " + id + "\n";
  return s;
}

TEST_CASE("a GL giving the spec's floats matches everywhere and makes the predictions stale",
          "[builtins][check]") {
  const Scene scene = two_draw_scene();
  const BuiltinCheck check = check_builtin_state(scene, spec_readback(scene));
  INFO(mismatch_list(check));
  CHECK(check.members == 185);
  CHECK(check.draws == 2);
  CHECK(check.renderer == "fake");
  // Light 1 at draw 1 is positional: its halfVector is the one pair the spec leaves undefined.
  CHECK(check.undefined == 1);
  CHECK(check.checked == 2 * 185 - 1);
  CHECK(check.matched == check.checked);
  CHECK(check.mismatches.empty());
  CHECK(check.known.empty());
  // Mesa's recorded deviations predict a zero halfVector for lights at the initial position and
  // a clamped spotCosCutoff for cutoff 180; this GL shows neither, so both records are stale.
  CHECK(check.stale ==
        std::vector<std::string>{"mesa-half-vector-default-position", "mesa-spot-cos-cutoff-180"});
  CHECK_FALSE(check.passed());
  REQUIRE(check.per_member.size() == 185u);
  const BuiltinMemberStats& half1 = check.per_member[index_of("gl_LightSource[1].halfVector")];
  CHECK(half1.undefined == 1);
  CHECK(half1.checked == 1);
  for (const BuiltinMemberStats& stats : check.per_member) {
    CHECK(stats.mismatches == 0);
    CHECK(stats.known == 0);
    CHECK(stats.max_bound_used <= 1.0);
  }
}

TEST_CASE("a GL giving the spec's floats at a draw no deviation concerns passes",
          "[builtins][check]") {
  const Scene scene = scene_no_deviation_concerns(1);
  const BuiltinCheck check = check_builtin_state(scene, spec_readback(scene));
  INFO(mismatch_list(check));
  CHECK(check.checked == 185);
  CHECK(check.matched == 185);
  CHECK(check.stale.empty());
  CHECK(check.passed());
}

// Two draws of one colour under colour material, mode diffuse, glMaterial diffuse (0.8, 0.8,
// 0.8): the state of mesa-color-material-not-reapplied at draw 1.
Scene unchanged_color_scene() {
  Scene scene = scene_no_deviation_concerns(2);
  for (Draw& d : scene.draws) {
    d.state.enable.color_material = true;
    d.state.color_material.mode = ColorMaterialMode::diffuse;
    d.vertices.resize(1);
    d.vertices[0].color = {1, 0.6, 0.2, 1};
  }
  return scene;
}

TEST_CASE("a record that holds only sometimes is not stale where the GL reads the spec's value",
          "[builtins][check]") {
  const Scene scene = unchanged_color_scene();
  const BuiltinCheck check = check_builtin_state(scene, spec_readback(scene));
  INFO(mismatch_list(check));
  CHECK(check.mismatches.empty());
  CHECK(check.stale.empty());
  CHECK(check.passed());
}

TEST_CASE("a sometimes record explains only the value it says the GL reads", "[builtins][check]") {
  const Scene scene = unchanged_color_scene();
  const std::size_t diffuse = index_of("gl_FrontMaterial.diffuse");
  for (const float planted : {0.8f, 0.3f}) {
    BuiltinReadback readback = spec_readback(scene);
    readback.draws[1][diffuse] = {planted, planted, planted, 1};
    const BuiltinCheck check = check_builtin_state(scene, readback);
    INFO("planted " << planted << "\n" << mismatch_list(check));
    if (planted == 0.8f) {  // the glMaterial value: the recorded deviation
      CHECK(check.mismatches.empty());
      REQUIRE(check.known.size() == 1u);
      CHECK(check.known[0].deviation == "mesa-color-material-not-reapplied");
    } else {  // neither the spec's nor the glMaterial value
      REQUIRE(check.mismatches.size() == 1u);
      CHECK(check.mismatches[0].member == "gl_FrontMaterial.diffuse");
      CHECK(check.known.empty());
    }
  }
}

TEST_CASE("a light product with the material's alpha is the record that predicts its colour",
          "[builtins][check]") {
  // Light 0 of diffuse alpha 0: the spec's d_cm * d_cli at draw 1 is (1, 0.6, 0.2, 0). Mesa
  // stores the material's alpha (mesa-light-product-alpha). A GL that also keeps the glMaterial
  // diffuse reads (0.8, 0.8, 0.8, 1): the colour-material record's value. One that applied the
  // colour after all reads (1, 0.6, 0.2, 1): the alpha record's. Either is known, not an
  // unexplained mismatch.
  struct Planting {
    BuiltinTexel read;
    const char* record;
  };
  for (const Planting& p : {Planting{{0.8f, 0.8f, 0.8f, 1.0f}, "mesa-color-material-not-reapplied"},
                            Planting{{1.0f, 0.6f, 0.2f, 1.0f}, "mesa-light-product-alpha"}}) {
    Scene scene = unchanged_color_scene();
    for (Draw& d : scene.draws) d.state.lights[0].diffuse = {1, 1, 1, 0};
    BuiltinReadback readback = spec_readback(scene);
    readback.draws[1][index_of("gl_FrontLightProduct[0].diffuse")] = p.read;
    const BuiltinCheck check = check_builtin_state(scene, readback);
    INFO(p.record << "\n" << mismatch_list(check));
    CHECK(check.mismatches.empty());
    REQUIRE(check.known.size() == 1u);
    CHECK(check.known[0].deviation == p.record);
  }
}

TEST_CASE("a product off by a lot is the one unexplained mismatch, naming member and draw",
          "[builtins][check]") {
  const Scene scene = two_draw_scene();
  BuiltinReadback readback = spec_readback(scene);
  const std::size_t i = index_of("gl_FrontLightProduct[0].diffuse");
  readback.draws[1][i][1] += 0.25f;
  const BuiltinCheck check = check_builtin_state(scene, readback);
  INFO(mismatch_list(check));
  REQUIRE(check.mismatches.size() == 1u);
  const BuiltinMismatch& m = check.mismatches.front();
  CHECK(m.member == "gl_FrontLightProduct[0].diffuse");
  CHECK(m.draw == 1);
  CHECK(m.deviation.empty());
  CHECK(m.compared == 4);
  // d_cm * d_cl0 = (0.9, 0.7, 0.1, 1) * (0.25, 0.5, 0.75, 1), green 0.35 read as 0.6.
  CHECK(m.expected.y == Approx(0.35));
  CHECK(m.got[1] == Approx(0.6f));
  CHECK(m.ulps > 1000);
  CHECK(m.text().find("gl_FrontLightProduct[0].diffuse at draw 1") != std::string::npos);
  CHECK(check.known.empty());
  CHECK(check.matched == check.checked - 1);
  CHECK(check.per_member[i].mismatches == 1);
  CHECK_FALSE(check.passed());
}

TEST_CASE("a stored value one ulp off is a mismatch of 1 ulp", "[builtins][check]") {
  const Scene scene = two_draw_scene();
  BuiltinReadback readback = spec_readback(scene);
  const std::size_t i = index_of("gl_LightSource[0].diffuse");
  float& red = readback.draws[0][i][0];
  REQUIRE(red == 1.0f);
  red = std::nextafter(red, 2.0f);
  const BuiltinCheck check = check_builtin_state(scene, readback);
  INFO(mismatch_list(check));
  REQUIRE(check.mismatches.size() == 1u);
  const BuiltinMismatch& m = check.mismatches.front();
  CHECK(m.member == "gl_LightSource[0].diffuse");
  CHECK(m.draw == 0);
  CHECK(m.ulps == 1);
  // A stored value has bound 0: it must come back bit for bit.
  CHECK(m.bound == glm::dvec4(0.0));
  CHECK(check.per_member[i].max_ulps == 1);
}

TEST_CASE("a derived matrix one ulp off on a non-trivial matrix is within its bound",
          "[builtins][check]") {
  const Scene scene = two_draw_scene();
  BuiltinReadback readback = spec_readback(scene);
  const std::size_t i = index_of("gl_ModelViewProjectionMatrix[0]");
  for (float& f : readback.draws[1][i]) {
    REQUIRE(f != 0.0f);  // every entry of the column is computed, none is a zero
    f = std::nextafter(f, std::numeric_limits<float>::infinity());
  }
  const BuiltinCheck check = check_builtin_state(scene, readback);
  INFO(mismatch_list(check));
  CHECK(check.mismatches.empty());
  CHECK(check.matched == check.checked);
  const BuiltinMemberStats& stats = check.per_member[i];
  CHECK(stats.max_ulps >= 1);
  CHECK(stats.max_ulps <= 2);
  CHECK(stats.max_bound_used > 0);
  CHECK(stats.max_bound_used <= 1);
}

TEST_CASE("a zero halfVector of a light at its initial position is Mesa's known deviation",
          "[builtins][check]") {
  Scene scene;
  scene.draws.resize(1);
  BuiltinReadback readback = spec_readback(scene);
  const std::size_t i = index_of("gl_LightSource[0].halfVector");
  readback.draws[0][i] = {0, 0, 0, 0};
  const BuiltinCheck check = check_builtin_state(scene, readback);
  INFO(mismatch_list(check));
  CHECK(check.mismatches.empty());
  REQUIRE(check.known.size() == 1u);
  const BuiltinMismatch& m = check.known.front();
  CHECK(m.member == "gl_LightSource[0].halfVector");
  CHECK(m.deviation == "mesa-half-vector-default-position");
  CHECK(m.ulps == INT64_MAX);  // a zero vector has no direction
  CHECK(m.text().find("[known: mesa-half-vector-default-position]") != std::string::npos);
  CHECK(check.per_member[i].known == 1);
  CHECK(check.per_member[i].mismatches == 0);
}

TEST_CASE("a zero halfVector of a light given another position is unexplained",
          "[builtins][check]") {
  const Scene scene = two_draw_scene();
  BuiltinReadback readback = spec_readback(scene);
  // Light 0 is at (1, 2, 3, 0) at draw 1, so Mesa computes its halfVector there.
  readback.draws[1][index_of("gl_LightSource[0].halfVector")] = {0, 0, 0, 0};
  const BuiltinCheck check = check_builtin_state(scene, readback);
  INFO(mismatch_list(check));
  REQUIRE(check.mismatches.size() == 1u);
  CHECK(check.mismatches.front().member == "gl_LightSource[0].halfVector");
  CHECK(check.mismatches.front().draw == 1);
  CHECK(check.known.empty());
}

TEST_CASE("a halfVector of any length in the spec's direction matches", "[builtins][check]") {
  Scene scene;
  scene.draws.resize(1);
  BuiltinReadback readback = spec_readback(scene);
  // h_i = (0, 0, 2) unnormalized, as GLSL 1.20 does not say the member is a unit vector.
  readback.draws[0][index_of("gl_LightSource[0].halfVector")] = {0, 0, 2, 0};
  const BuiltinCheck check = check_builtin_state(scene, readback);
  INFO(mismatch_list(check));
  CHECK(check.mismatches.empty());
  CHECK(check.matched == check.checked);
}

TEST_CASE("a NaN or an infinity never matches, even where the bound is large",
          "[builtins][check]") {
  const Scene scene = two_draw_scene();
  BuiltinReadback readback = spec_readback(scene);
  readback.draws[1][index_of("gl_ModelViewProjectionMatrixInverse[2]")][0] =
      std::numeric_limits<float>::quiet_NaN();
  readback.draws[1][index_of("gl_NormalScale")][0] = std::numeric_limits<float>::infinity();
  const BuiltinCheck check = check_builtin_state(scene, readback);
  INFO(mismatch_list(check));
  REQUIRE(check.mismatches.size() == 2u);
  CHECK(check.mismatches[0].member == "gl_ModelViewProjectionMatrixInverse[2]");
  CHECK(check.mismatches[0].ulps == INT64_MAX);
  CHECK(check.mismatches[0].text().find("not a number") != std::string::npos);
  CHECK(check.mismatches[1].member == "gl_NormalScale");
}

TEST_CASE("components the spec does not define are not compared", "[builtins][check]") {
  const Scene scene = two_draw_scene();
  BuiltinReadback readback = spec_readback(scene);
  // sceneColor's alpha (GLSL 1.20 gives no rule), spotDirection's padding w, a float's yzw.
  readback.draws[1][index_of("gl_FrontLightModelProduct.sceneColor")][3] = 42;
  readback.draws[1][index_of("gl_LightSource[1].spotDirection")][3] = 42;
  readback.draws[1][index_of("gl_FrontMaterial.shininess")][2] = 42;
  readback.draws[1][index_of("gl_NormalMatrix[1]")][3] = 42;
  const BuiltinCheck check = check_builtin_state(scene, readback);
  INFO(mismatch_list(check));
  CHECK(check.mismatches.empty());
  // ... while the defined components are.
  readback.draws[1][index_of("gl_FrontLightModelProduct.sceneColor")][2] += 0.5f;
  CHECK(check_builtin_state(scene, readback).mismatches.size() == 1u);
}

// A readback that lost its last draw, or a row cut short, is refused as a whole, never passed
// with the missing pairs unchecked.
TEST_CASE("a readback missing a draw or members does not pass", "[builtins][check]") {
  const Scene scene = scene_no_deviation_concerns(2);
  REQUIRE(check_builtin_state(scene, spec_readback(scene)).passed());
  BuiltinReadback missing_draw = spec_readback(scene);
  missing_draw.draws.pop_back();
  BuiltinReadback short_rows = spec_readback(scene);
  for (auto& row : short_rows.draws) row.resize(3);
  const BuiltinCheck one_draw = check_builtin_state(scene, missing_draw);
  INFO("one draw of two: checked " << one_draw.checked << " pairs, passed " << one_draw.passed());
  CHECK_FALSE(one_draw.passed());
  const BuiltinCheck three_members = check_builtin_state(scene, short_rows);
  INFO("3 members of 185: checked " << three_members.checked << " pairs, passed "
                                    << three_members.passed());
  CHECK_FALSE(three_members.passed());
}

TEST_CASE("float_ulps counts representable steps", "[builtins][check]") {
  CHECK(float_ulps(1.0f, std::nextafter(1.0f, 2.0f)) == 1);
  CHECK(float_ulps(std::nextafter(1.0f, 2.0f), 1.0f) == 1);
  CHECK(float_ulps(1.0f, 1.0f) == 0);
  CHECK(float_ulps(0.0f, -0.0f) == 0);
  CHECK(float_ulps(-1.0f, std::nextafter(-1.0f, -2.0f)) == 1);
  // Across zero: -denorm_min, 0, +denorm_min.
  const float tiny = std::numeric_limits<float>::denorm_min();
  CHECK(float_ulps(-tiny, tiny) == 2);
  // 1.0 and 2.0 are 2^23 floats apart.
  CHECK(float_ulps(1.0f, 2.0f) == (std::int64_t{1} << 23));
  CHECK(float_ulps(std::numeric_limits<float>::quiet_NaN(), 1.0f) == INT64_MAX);
  CHECK(float_ulps(1.0f, std::numeric_limits<float>::quiet_NaN()) == INT64_MAX);
}

}  // namespace
}  // namespace glc
