#include "harness/grade/diagnosis.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "harness/backends/catalog.h"
#include "harness/backends/reference_backend.h"
#include "harness/backends/test_scenes.h"
#include "harness/grade/mistakes.h"
#include "harness/isolation/isolated_render.h"
#include "scene/backend_names.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPhong = "reference-phong";

// A 64 x 64 sphere under light 0, directional from the upper right front, with a highlight:
// each test adds what its mistake needs.
Scene sphere_scene(int slices = 24, int stacks = 12) {
  Scene s;
  s.width = s.height = 64;
  Draw d = testing::sphere_draw(slices, stacks);
  FixedFunctionState& st = d.state;
  st.enable.lighting = st.enable.depth_test = st.enable.normalize = true;
  st.lights[0].enabled = true;
  st.lights[0].position = {0.5, 0.5, 1, 0};
  st.front_material.diffuse = {0.2, 0.3, 0.8, 1};
  st.front_material.specular = {0.8, 0.8, 0.8, 1};
  st.front_material.shininess = 16;
  s.draws.push_back(d);
  return s;
}

Draw& draw_of(Scene& s) {
  return s.draws[0];
}
Light& light_of(Scene& s, int i) {
  return s.draws[0].state.lights[i];
}

LoadedCase loaded(const Scene& scene) {
  LoadedCase c;
  c.name = "diagnosis_test";
  c.scene = scene;
  return c;
}

Image render_with(const Scene& scene, const Mistake& m, const std::string& expected) {
  const auto backend = make_reference_backend(backend_with_mistake(expected, m),
                                              CoverageProfile::llvmpipe(), m.reference);
  RenderResult r = backend->render(scene_with_mistake(scene, m));
  REQUIRE(r.image.has_value());
  return *r.image;
}

// The scene in which each mistake matters.
Scene scene_for(std::string_view name) {
  Scene s = sphere_scene();
  if (name == "no_light_ambient") light_of(s, 0).ambient = {0.3, 0.3, 0.3, 1};
  if (name == "no_emission") draw_of(s).state.front_material.emission = {0.3, 0.1, 0, 1};
  if (name == "unnormalized_interpolated_normal" || name == "per_vertex_lighting") {
    s = sphere_scene(8, 4);
    draw_of(s).state.enable.normalize = false;
  }
  if (name == "modelview_normal") {
    draw_of(s).modelview = glm::dmat4(1.0);
    draw_of(s).modelview[0][0] = 1.1;
    draw_of(s).modelview[1][1] = 0.5;
  }
  // A rotated sphere looks the same under a fixed light; a light that turns with it does not.
  if (name == "object_space_light")
    draw_of(s).modelview = glm::dmat4(glm::dvec4(0, 0, -1, 0), glm::dvec4(0, 1, 0, 0),
                                      glm::dvec4(1, 0, 0, 0), glm::dvec4(0, 0, 0, 1));
  if (name == "no_attenuation" || name == "no_spot") {
    light_of(s, 0).position = {0.3, 0.3, 2, 1};
    light_of(s, 0).linear_attenuation = name == "no_attenuation" ? 0.8 : 0.0;
    if (name == "no_spot") {
      light_of(s, 0).spot_direction = {-0.15, -0.15, -1};
      light_of(s, 0).spot_cutoff = 20;
      light_of(s, 0).spot_exponent = 4;
    }
  }
  if (name == "first_light_only" || name == "all_lights_enabled") {
    light_of(s, 1).enabled = name == "first_light_only";
    light_of(s, 1).position = {-1, -0.2, 0.5, 0};
    light_of(s, 1).diffuse = {0.1, 0.7, 0.1, 1};
  }
  if (name == "specular_without_diffuse_gate") {
    light_of(s, 0).position = {1, 0.2, -0.4, 0};  // from the side and behind
    draw_of(s).state.front_material.shininess = 2;
  }
  // A square seen from behind: two-sided lighting lights its back with -n, away from the light.
  if (name == "one_sided") {
    s = testing::quad_scene({0, 0, 1}, {0.8, 0.6, 0.4, 1}, true);
    draw_of(s).state.light_model.two_side = true;
  }
  if (name == "no_clamp") {
    light_of(s, 0).position = {1, 0, 0, 0};
    draw_of(s).state.light_model.ambient = {0.5, 0.5, 0.5, 1};
  }
  return s;
}

TEST_CASE("each mistake's own image is diagnosed as that mistake, first") {
  for (const Mistake& m : mistake_catalogue()) {
    const std::string name(m.name);
    INFO(name);
    const Scene scene = scene_for(name);
    const Diagnosis d = diagnose(loaded(scene), kPhong, render_with(scene, m, kPhong), Tolerance{});
    INFO(d.feedback);
    REQUIRE_FALSE(d.mistakes.empty());
    CHECK(d.mistakes.front() == name);
    CHECK(
        d.feedback.starts_with("your image matches the reference with " + std::string(m.feedback)));
  }
}

TEST_CASE("a correct image gets no diagnosis") {
  for (const Mistake& m : mistake_catalogue()) {
    const Scene scene = scene_for(m.name);
    const auto reference = make_reference_backend(kPhong);
    const Diagnosis d =
        diagnose(loaded(scene), kPhong, *reference->render(scene).image, Tolerance{});
    CHECK(d.mistakes.empty());
    CHECK(d.feedback.empty());
  }
}

TEST_CASE("a mistake that leaves the image unchanged is never named") {
  // No emission in the scene: no_emission's image is the correct one, so it explains nothing;
  // the student's image here is the one without global ambient.
  const Scene scene = sphere_scene();
  const Image student = render_with(scene, *find_mistake("no_global_ambient"), kPhong);
  const Diagnosis d = diagnose(loaded(scene), kPhong, student, Tolerance{});
  for (const std::string& name : d.mistakes) CHECK(name != "no_emission");
}

TEST_CASE("an image explained by no mistake gets no diagnosis, or a closest one clearly better") {
  const Scene scene = sphere_scene();
  Image student(scene.width, scene.height);  // all black: nothing explains it
  for (std::size_t i = 3; i < student.rgba8.size(); i += 4) student.rgba8[i] = 255;
  const Diagnosis black = diagnose(loaded(scene), kPhong, student, Tolerance{});
  CHECK(black.mistakes.empty());

  // The reflection mistake with one pixel off: no exact match, but it removes nearly every
  // failing pixel, so it is named as the closest.
  Image near = render_with(scene, *find_mistake("reflection_specular"), kPhong);
  const std::size_t centre = (32 * 64 + 32) * 4;
  near.rgba8[centre] = static_cast<std::uint8_t>(near.rgba8[centre] ^ 0x80);
  const Diagnosis d = diagnose(loaded(scene), kPhong, near, Tolerance{0, 0});
  REQUIRE(d.mistakes.size() == 1);
  CHECK(d.mistakes.front() == "reflection_specular");
  CHECK(d.feedback.starts_with("your image is closest to the reference with the reflection"));
}

TEST_CASE("the diagnosis is the same on every call") {
  const Scene scene = scene_for("first_light_only");
  const Image student = render_with(scene, *find_mistake("first_light_only"), kPhong);
  const Diagnosis a = diagnose(loaded(scene), kPhong, student, Tolerance{});
  const Diagnosis b = diagnose(loaded(scene), kPhong, student, Tolerance{});
  CHECK(a.mistakes == b.mistakes);
  CHECK(a.feedback == b.feedback);
}

// The example class's students (examples/grading/submissions/), each rendered by its own
// shaders on a case of cases/ that exposes its mistake, as `glconform grade` renders them.
struct StudentCase {
  const char* student;
  const char* case_name;
  const char* mistake;
  // normalize/non_uniform enables GL_NORMALIZE, which the reference applies per vertex and a
  // shader never does: even alice_correct differs there in 10 pixels by 2 LSB, so ivan's image
  // is closest to modelview_normal's without matching it exactly.
  bool exact = true;
};
constexpr StudentCase kStudents[] = {
    {"bob_reflection", "basics/specular_32", "reflection_specular"},
    {"erin_no_global_ambient", "basics/ambient_diffuse", "no_global_ambient"},
    {"frank_no_light_ambient", "ambient/light_ambient", "no_light_ambient"},
    {"grace_no_emission", "emission/plus_diffuse", "no_emission"},
    {"heidi_unnormalized_interpolated_normal", "shading/coarse_phong",
     "unnormalized_interpolated_normal"},
    {"ivan_modelview_normal", "normalize/non_uniform", "modelview_normal", false},
    {"judy_object_space_light", "shading/coarse_phong", "object_space_light"},
    {"mallory_per_vertex_lighting", "shading/coarse_phong", "per_vertex_lighting"},
    {"niaj_specular_without_diffuse_gate", "basics/specular_1", "specular_without_diffuse_gate"},
    {"olivia_no_clamp", "ambient/light_ambient", "no_clamp"},
};

TEST_CASE("each example student is diagnosed as the mistake its shaders make") {
  const fs::path root(GLC_SOURCE_DIR);
  for (const StudentCase& s : kStudents) {
    INFO(s.student << " on " << s.case_name);
    const fs::path folder = root / "examples/grading/submissions" / s.student;
    const fs::path case_path = root / "cases" / (std::string(s.case_name) + ".yaml");
    const LoadedCase c =
        load_case(case_path.string(), (root / "cases").string(), backend_vocabulary());
    const std::string backend =
        user_shader_name({(folder / "phong.vert").string(), (folder / "phong.frag").string()});
    const RenderResult r = render_isolated(case_path.string(), backend);
    if (r.failure && r.failure->kind == RenderFailure::Kind::not_supported) {
      WARN("OSMesa llvmpipe not available: " << r.failure->message);
      return;
    }
    INFO((r.failure ? r.failure->message : std::string()));
    REQUIRE(r.image.has_value());
    const Diagnosis d = diagnose(c, kPhong, *r.image, Tolerance{});
    INFO(d.feedback);
    REQUIRE_FALSE(d.mistakes.empty());
    CHECK(d.mistakes.front() == s.mistake);
    CHECK(d.feedback.starts_with(s.exact ? "your image matches" : "your image is closest to"));
  }
}

TEST_CASE("the correct example student gets no diagnosis") {
  const fs::path root(GLC_SOURCE_DIR);
  const fs::path folder = root / "examples/grading/submissions/alice_correct";
  const fs::path case_path = root / "cases/basics/specular_32.yaml";
  const LoadedCase c =
      load_case(case_path.string(), (root / "cases").string(), backend_vocabulary());
  const RenderResult r = render_isolated(
      case_path.string(),
      user_shader_name({(folder / "phong.vert").string(), (folder / "phong.frag").string()}));
  if (r.failure && r.failure->kind == RenderFailure::Kind::not_supported) {
    WARN("OSMesa llvmpipe not available: " << r.failure->message);
    return;
  }
  REQUIRE(r.image.has_value());
  CHECK(diagnose(c, kPhong, *r.image, Tolerance{}).mistakes.empty());
}

}  // namespace
}  // namespace glc
