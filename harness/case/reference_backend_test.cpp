// A loaded case through the four reference backends (harness/backends/reference_backend.cpp):
// each name renders exactly what glc::render gives for its RenderOptions, and the variants
// differ where they should (per-fragment lighting moves a sharp highlight; float stays close).
#include <filesystem>
#include <fstream>

#include <unistd.h>
#include <catch2/catch.hpp>

#include "harness/backends/backend.h"
#include "harness/backends/catalog.h"
#include "harness/backends/reference_backend.h"
#include "harness/case/load_case.h"
#include "reference_impl/render.h"

namespace {

glc::Scene specular_sphere() {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("glc_reference_backend_test." + std::to_string(getpid()) + ".yaml");
  std::ofstream(path) << R"(
size: [48, 48]
projection: {ortho: {left: -1.2, right: 1.2, bottom: -1.2, top: 1.2, near: -2, far: 2}}
lights: [{index: 0, position: [1, 1, 1, 0]}]
material: {specular: [1, 1, 1, 1], shininess: 60}
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {slices: 12, stacks: 6}}
)";
  return glc::load_case(path.string(), "cases", glc::backend_vocabulary()).scene;
}

int max_difference(const glc::Image& a, const glc::Image& b) {
  int most = 0;
  for (std::size_t i = 0; i < a.rgba8.size(); ++i)
    most = std::max(most, std::abs(int(a.rgba8[i]) - int(b.rgba8[i])));
  return most;
}

}  // namespace

TEST_CASE("each reference backend renders what glc::render gives for its options") {
  const glc::Scene scene = specular_sphere();
  struct Expected {
    const char* name;
    glc::Precision precision;
    glc::Shading shading;
    const char* renderer;
  };
  const Expected variants[] = {
      {"reference", glc::Precision::double_precision, glc::Shading::fixed_function,
       "glconform reference (double, fixed-function)"},
      {"reference-phong", glc::Precision::double_precision, glc::Shading::phong,
       "glconform reference (double, per-fragment Phong)"},
      {"reference-float", glc::Precision::single_precision, glc::Shading::fixed_function,
       "glconform reference (float, fixed-function)"},
      {"reference-phong-float", glc::Precision::single_precision, glc::Shading::phong,
       "glconform reference (float, per-fragment Phong)"},
  };
  for (const Expected& v : variants) {
    INFO(v.name);
    CHECK(glc::find_backend(v.name)->kind == glc::BackendKind::reference);
    const std::unique_ptr<glc::Backend> backend = glc::make_backend(v.name);
    REQUIRE(backend);
    CHECK(backend->name() == v.name);
    const glc::RenderResult result = backend->render(scene);
    REQUIRE(result.image);
    CHECK_FALSE(result.failure);
    CHECK(result.renderer == v.renderer);
    glc::RenderOptions options;
    options.precision = v.precision;
    options.shading = v.shading;
    CHECK(result.image->rgba8 == glc::render(scene, options).rgba8);
  }
  CHECK(glc::find_backend("osmesa")->kind != glc::BackendKind::reference);
  CHECK(glc::make_reference_backend("osmesa") == nullptr);
}

TEST_CASE("the reference variants differ where they should") {
  const glc::Scene scene = specular_sphere();
  const auto image = [&](const char* name) {
    return *glc::make_backend(name)->render(scene).image;
  };
  // A 12 x 6 sphere is coarse: Gouraud and Phong highlights differ by far more than rounding.
  CHECK(max_difference(image("reference"), image("reference-phong")) > 16);
  // Single precision changes at most a few LSB.
  CHECK(max_difference(image("reference"), image("reference-float")) <= 2);
  CHECK(max_difference(image("reference-phong"), image("reference-phong-float")) <= 2);
}
