// Primitive assembly (spec 2.6.1) and the flat-shading provoking vertex of each primitive type
// (spec table 2.12, as measured on llvmpipe in docs/mesa-notes.md).
#include "reference_impl/primitive_assembly.h"

#include <catch2/catch.hpp>

namespace glc {
namespace {

std::vector<int> provoking(Primitive p, int n) {
  std::vector<int> out;
  for (const AssembledTriangle& t : assemble(p, n, QuadDiagonal::v1_v3))
    if (out.empty() || out.back() != t.provoking) out.push_back(t.provoking);
  return out;
}

TEST_CASE("provoking vertex of each primitive type", "[assembly]") {
  CHECK(provoking(Primitive::triangles, 6) == std::vector{2, 5});
  CHECK(provoking(Primitive::triangle_strip, 6) == std::vector{2, 3, 4, 5});
  CHECK(provoking(Primitive::triangle_fan, 6) == std::vector{2, 3, 4, 5});
  CHECK(provoking(Primitive::quads, 8) == std::vector{3, 7});
  CHECK(provoking(Primitive::quad_strip, 8) == std::vector{3, 5, 7});
  CHECK(provoking(Primitive::polygon, 5) == std::vector{0});
}

TEST_CASE("a quad is split along the diagonal asked for", "[assembly]") {
  const auto flat = assemble(Primitive::quads, 4, QuadDiagonal::v1_v3);
  const auto smooth = assemble(Primitive::quads, 4, QuadDiagonal::v0_v2);
  REQUIRE(flat.size() == 2);
  REQUIRE(smooth.size() == 2);
  CHECK(flat[0].vertices == std::array{0, 1, 3});
  CHECK(flat[1].vertices == std::array{1, 2, 3});
  CHECK(smooth[0].vertices == std::array{0, 1, 2});
  CHECK(smooth[1].vertices == std::array{0, 2, 3});
}

TEST_CASE("triangle counts, incomplete primitives ignored", "[assembly]") {
  CHECK(assemble(Primitive::triangles, 8, QuadDiagonal::v0_v2).size() == 2);
  CHECK(assemble(Primitive::triangle_strip, 7, QuadDiagonal::v0_v2).size() == 5);
  CHECK(assemble(Primitive::triangle_fan, 2, QuadDiagonal::v0_v2).empty());
  CHECK(assemble(Primitive::quads, 11, QuadDiagonal::v0_v2).size() == 4);
  CHECK(assemble(Primitive::quad_strip, 9, QuadDiagonal::v0_v2).size() == 6);
  CHECK(assemble(Primitive::polygon, 6, QuadDiagonal::v0_v2).size() == 4);
}

// Twice the signed area of triangle t over the given 2D points.
double winding(const AssembledTriangle& t, const std::vector<glm::dvec2>& p) {
  const glm::dvec2 a = p[t.vertices[0]], b = p[t.vertices[1]], c = p[t.vertices[2]];
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

TEST_CASE("every triangle keeps its primitive's winding", "[assembly]") {
  // A zigzag strip / quad strip along x: 0 (0,0), 1 (0,1), 2 (1,0), 3 (1,1), ...; its first
  // triangle (0,0),(0,1),(1,0) is clockwise, so every triangle must be clockwise.
  std::vector<glm::dvec2> zigzag;
  for (int i = 0; i < 8; ++i) zigzag.push_back({i / 2, i % 2});
  for (Primitive p : {Primitive::triangle_strip, Primitive::quad_strip})
    for (const AssembledTriangle& t : assemble(p, 8, QuadDiagonal::v0_v2))
      CHECK(winding(t, zigzag) < 0);
  // A counter-clockwise convex octagon as fan, polygon; two counter-clockwise quads.
  std::vector<glm::dvec2> octagon;
  for (int i = 0; i < 8; ++i) octagon.push_back({std::cos(i * M_PI / 4), std::sin(i * M_PI / 4)});
  for (Primitive p : {Primitive::triangle_fan, Primitive::polygon})
    for (const AssembledTriangle& t : assemble(p, 8, QuadDiagonal::v0_v2))
      CHECK(winding(t, octagon) > 0);
  const std::vector<glm::dvec2> quads = {{0, 0}, {1, 0}, {1, 1}, {0, 1},
                                         {2, 0}, {3, 0}, {3, 1}, {2, 1}};
  for (QuadDiagonal m : {QuadDiagonal::v1_v3, QuadDiagonal::v0_v2})
    for (const AssembledTriangle& t : assemble(Primitive::quads, 8, m))
      CHECK(winding(t, quads) > 0);
}

}  // namespace
}  // namespace glc
