// The meshes through the reference renderer: with back faces culled each mesh still shows its lit
// outside, and with front faces culled only its unlit inside remains. This checks the winding in
// window space, end to end, which meshes_test.cpp checks in object space.
#include <filesystem>
#include <fstream>

#include <unistd.h>
#include <catch2/catch.hpp>

#include "harness/backends/catalog.h"
#include "harness/case/load_case.h"
#include "reference_impl/render.h"

namespace {

// A mesh seen from +z under a white directional light from +z, no ambient anywhere, so a lit
// front face is bright and a back face (normal away from the light, two_side off) is black.
std::string mesh_case(const std::string& mesh, const std::string& culled, int angle = 20) {
  return "size: [32, 32]\n"
         "projection: {ortho: {left: -1.5, right: 1.5, bottom: -1.5, top: 1.5, near: -5, far: 5}}\n"
         "light_model: {ambient: [0, 0, 0, 1]}\n"
         "lights: [{index: 0, position: [0, 0, 1, 0]}]\n"
         "material: {ambient: [0, 0, 0, 1], diffuse: [1, 1, 1, 1]}\n"
         "enable: [lighting, depth_test, cull_face]\n"
         "cull_face: " +
         culled +
         "\n"
         "draws:\n"
         "  - mesh: " +
         mesh +
         "\n"
         "    transform: [{rotate: {angle: " +
         std::to_string(angle) + ", axis: [1, 1, 0]}}]\n";
}

// The red channel at GL window pixel (x, y).
int red_at(const std::string& text, int x = 16, int y = 16) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("glc_mesh_render_test." + std::to_string(getpid()) + ".yaml");
  std::ofstream(path) << text;
  const glc::Image image =
      glc::render(glc::load_case(path.string(), "cases", glc::backend_vocabulary()).scene);
  return image.pixel(x, y)[0];
}

}  // namespace

TEST_CASE("culling back faces keeps a mesh's lit outside; culling front faces leaves its inside") {
  const char* meshes[] = {
      "{sphere: {slices: 16, stacks: 8}}",
      "{sphere: {slices: 16, stacks: 8, primitive: triangles}}",
      "{cube: {size: 1.5}}",
      "{cube: {size: 1.5, primitive: triangles}}",
  };
  for (const char* mesh : meshes) {
    INFO(mesh);
    CHECK(red_at(mesh_case(mesh, "back")) > 200);  // n . L = cos(20 degrees) ~ 0.94
    CHECK(red_at(mesh_case(mesh, "front")) == 0);
  }
}

TEST_CASE("a torus shows the lit top of its tube only with back faces culled") {
  // Unrotated, the tube's top at x = 0.6 (pixel 22) faces the light: n = (0, 0, 1).
  for (const char* mesh :
       {"{torus: {major_radius: 0.6, minor_radius: 0.4}}",
        "{torus: {major_radius: 0.6, minor_radius: 0.4, primitive: triangles}}"}) {
    INFO(mesh);
    CHECK(red_at(mesh_case(mesh, "back", 0), 22, 16) > 240);
    CHECK(red_at(mesh_case(mesh, "front", 0), 22, 16) == 0);
  }
}

TEST_CASE("a grid faces +z: visible with back faces culled, gone with front faces culled") {
  const std::string grid = "{grid: {n: 4, size: 2}}";
  CHECK(red_at(mesh_case(grid, "back")) > 200);
  CHECK(red_at(mesh_case(grid, "front")) == 0);
  CHECK(red_at(mesh_case("{grid: {n: 4, size: 2, primitive: quads}}", "front")) == 0);
}
