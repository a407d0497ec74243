// The most work a case may ask for (cases/README.md "Limits"). A case file is small, but YAML
// aliases repeat a node for free and a mesh multiplies its parameters: a 1.4 KB case drawing one
// 1024 x 1024 sphere 200 times asks for 420 million vertices. Each bound is checked while the
// case is loaded, before the memory it stands for is allocated, and a case past one is refused
// at the node that crossed it, naming the limit.
#pragma once

#include <cstdint>
#include <string>

#include <yaml-cpp/yaml.h>

#include "scene/scene.h"

namespace glc {

// YAML nodes, every alias counted as often as it is used. A 4 MiB file without aliases has
// fewer (each node takes at least two bytes).
inline constexpr std::uint64_t kMaxYamlNodes = std::uint64_t{1} << 21;
// Vertices and triangles of all draws together, after meshes are tessellated and aliases
// expanded: the suite's largest case has 6,144 vertices. A vertex costs the lighting equation,
// a triangle its setup and rasterization; strips and fans make about one triangle per vertex.
inline constexpr std::uint64_t kMaxVertices = std::uint64_t{1} << 20;
inline constexpr std::uint64_t kMaxTriangles = std::uint64_t{1} << 19;
// Framebuffer pixels times `draws` entries: a draw may cover every pixel, so this bounds the
// fragments a case shades (8192 x 8192 with 16 draws, or 1024 x 1024 with 1,024).
inline constexpr std::uint64_t kMaxPixelDraws = std::uint64_t{1} << 30;
// Nesting of YAML lists and mappings: the suite's cases nest at most 7 deep.
inline constexpr int kMaxYamlDepth = 64;

// Throws CaseError at the node where the count passes kMaxYamlNodes. Stops counting there, so a
// tree of exponentially many nodes through nested aliases costs kMaxYamlNodes steps at most.
void check_yaml_size(const YAML::Node& root, const std::string& file);

// The triangles GL assembles from `vertices` vertices of `primitive` (spec 2.6.1): quads and
// quad strips as two triangles each, polygons as a fan.
std::uint64_t triangle_count(Primitive primitive, std::uint64_t vertices);

// Running totals of a case's draws, each added before the draw is built.
class WorkTally {
 public:
  explicit WorkTally(const std::string& file) : file_(file) {}
  // Throws CaseError at `at` when the totals would pass kMaxVertices or kMaxTriangles.
  void add(std::uint64_t vertices, std::uint64_t triangles, const YAML::Node& at);

 private:
  const std::string& file_;
  std::uint64_t vertices_ = 0;
  std::uint64_t triangles_ = 0;
};

// Throws CaseError at `draws` when width * height * draw entries passes kMaxPixelDraws.
void check_pixel_draws(int width, int height, const YAML::Node& draws, const std::string& file);

}  // namespace glc
