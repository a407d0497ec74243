// The built-in meshes: vertex counts, unit normals that point outwards, counter-clockwise
// winding seen from outside (the geometric normal of each triangle agrees with its vertices').
#include <catch2/catch.hpp>
#include <glm/glm.hpp>

#include "harness/case/meshes.h"

namespace {

struct Triangle {
  const glc::Vertex *a, *b, *c;
};

// The triangles GL forms from a primitive's vertices (spec 2.6.1), in the winding GL uses:
// odd triangles of a strip are reversed, quads split along their first diagonal.
std::vector<Triangle> triangles_of(const glc::MeshPart& part) {
  const std::vector<glc::Vertex>& v = part.vertices;
  std::vector<Triangle> out;
  switch (part.primitive) {
    case glc::Primitive::triangles:
      for (std::size_t i = 0; i + 2 < v.size(); i += 3)
        out.push_back({&v[i], &v[i + 1], &v[i + 2]});
      break;
    case glc::Primitive::triangle_strip:
      for (std::size_t i = 0; i + 2 < v.size(); ++i)
        out.push_back(i % 2 == 0 ? Triangle{&v[i], &v[i + 1], &v[i + 2]}
                                 : Triangle{&v[i + 1], &v[i], &v[i + 2]});
      break;
    case glc::Primitive::quads:
      for (std::size_t i = 0; i + 3 < v.size(); i += 4) {
        out.push_back({&v[i], &v[i + 1], &v[i + 2]});
        out.push_back({&v[i], &v[i + 2], &v[i + 3]});
      }
      break;
    case glc::Primitive::quad_strip:
      for (std::size_t i = 0; i + 3 < v.size(); i += 2) {
        out.push_back({&v[i], &v[i + 1], &v[i + 3]});
        out.push_back({&v[i], &v[i + 3], &v[i + 2]});
      }
      break;
    default:
      FAIL("primitive not used by meshes");
  }
  return out;
}

glm::dvec3 xyz(const glc::Vertex& v) {
  return glm::dvec3(v.position);
}

// Counts triangles with area whose geometric normal disagrees with the mean vertex normal,
// and non-degenerate ones; every vertex normal must be unit length.
struct WindingCount {
  int non_degenerate = 0;
  int wrong = 0;
};

WindingCount check_winding(const std::vector<glc::MeshPart>& parts) {
  WindingCount count;
  for (const glc::MeshPart& part : parts)
    for (const Triangle& t : triangles_of(part)) {
      for (const glc::Vertex* v : {t.a, t.b, t.c}) CHECK(glm::length(v->normal) == Approx(1));
      const glm::dvec3 n = glm::cross(xyz(*t.b) - xyz(*t.a), xyz(*t.c) - xyz(*t.a));
      if (glm::length(n) < 1e-12) continue;
      ++count.non_degenerate;
      if (glm::dot(n, t.a->normal + t.b->normal + t.c->normal) <= 0) ++count.wrong;
    }
  return count;
}

std::size_t vertex_count(const std::vector<glc::MeshPart>& parts) {
  std::size_t n = 0;
  for (const glc::MeshPart& p : parts) n += p.vertices.size();
  return n;
}

}  // namespace

TEST_CASE("sphere as strips: one per stack, counter-clockwise from outside, normals radial") {
  const auto parts = glc::sphere_mesh(2.0, 12, 6, glc::Primitive::triangle_strip);
  REQUIRE(parts.size() == 6);
  CHECK(parts[0].primitive == glc::Primitive::triangle_strip);
  CHECK(parts[0].vertices.size() == 2 * 13);
  for (const auto& p : parts)
    for (const glc::Vertex& v : p.vertices) {
      CHECK(glm::length(xyz(v)) == Approx(2));
      CHECK(glm::length(glm::normalize(xyz(v)) - v.normal) == Approx(0).margin(1e-12));
    }
  const WindingCount w = check_winding(parts);
  CHECK(w.non_degenerate == 2 * 12 * 6 - 2 * 12);  // each pole stack has 12 degenerate
  CHECK(w.wrong == 0);
}

TEST_CASE("sphere as triangles: no degenerate pole triangles, same winding") {
  const auto parts = glc::sphere_mesh(1.0, 8, 4, glc::Primitive::triangles);
  REQUIRE(parts.size() == 1);
  CHECK(parts[0].vertices.size() == 3 * (2 * 8 * 4 - 2 * 8));
  const WindingCount w = check_winding(parts);
  CHECK(w.non_degenerate == 2 * 8 * 4 - 2 * 8);
  CHECK(w.wrong == 0);
}

TEST_CASE("cube: 24 vertices as 6 quads with face normals, or 12 triangles") {
  const auto quads = glc::cube_mesh(2.0, glc::Primitive::quads);
  REQUIRE(quads.size() == 1);
  CHECK(quads[0].vertices.size() == 24);
  for (const glc::Vertex& v : quads[0].vertices) {
    CHECK(glm::dot(xyz(v), v.normal) == Approx(1));  // on the face the normal names
    CHECK(std::abs(v.position.x) == Approx(1));
  }
  CHECK(check_winding(quads).wrong == 0);
  const auto triangles = glc::cube_mesh(1.0, glc::Primitive::triangles);
  CHECK(triangles[0].vertices.size() == 36);
  const WindingCount w = check_winding(triangles);
  CHECK(w.non_degenerate == 12);
  CHECK(w.wrong == 0);
}

TEST_CASE("torus: quad strips per ring or triangles, normals away from the tube's centre") {
  const auto strips = glc::torus_mesh(1.0, 0.25, 6, 10, glc::Primitive::quad_strip);
  REQUIRE(strips.size() == 10);
  CHECK(strips[0].vertices.size() == 2 * 7);
  for (const auto& p : strips)
    for (const glc::Vertex& v : p.vertices) {
      const glm::dvec3 ring = glm::normalize(glm::dvec3(v.position.x, v.position.y, 0));
      CHECK(glm::length(xyz(v) - ring - 0.25 * v.normal) == Approx(0).margin(1e-12));
    }
  const WindingCount w = check_winding(strips);
  CHECK(w.non_degenerate == 2 * 6 * 10);
  CHECK(w.wrong == 0);
  const auto triangles = glc::torus_mesh(1.0, 0.25, 6, 10, glc::Primitive::triangles);
  CHECK(vertex_count(triangles) == 3 * 2 * 6 * 10);
  CHECK(check_winding(triangles).wrong == 0);
}

TEST_CASE("grid: n x n cells over [-size/2, size/2] in z = 0, normal +z") {
  const auto triangles = glc::grid_mesh(4, 2.0, glc::Primitive::triangles);
  CHECK(triangles[0].vertices.size() == 4 * 4 * 6);
  double min_x = 1e9, max_x = -1e9;
  for (const glc::Vertex& v : triangles[0].vertices) {
    CHECK(v.position.z == 0);
    CHECK(v.normal == glm::dvec3{0, 0, 1});
    min_x = std::min(min_x, v.position.x);
    max_x = std::max(max_x, v.position.x);
  }
  CHECK(min_x == -1);
  CHECK(max_x == 1);
  const WindingCount w = check_winding(triangles);
  CHECK(w.non_degenerate == 32);
  CHECK(w.wrong == 0);
  const auto quads = glc::grid_mesh(3, 1.0, glc::Primitive::quads);
  CHECK(quads[0].primitive == glc::Primitive::quads);
  CHECK(quads[0].vertices.size() == 3 * 3 * 4);
  CHECK(check_winding(quads).wrong == 0);
}

namespace {

// What a built mesh holds: its vertices and the triangles GL assembles from its parts.
glc::MeshSize built_size(const std::vector<glc::MeshPart>& parts) {
  glc::MeshSize size;
  for (const glc::MeshPart& p : parts) {
    size.vertices += p.vertices.size();
    size.triangles += triangles_of(p).size();
  }
  return size;
}

void check_size(const glc::MeshSize& predicted, const std::vector<glc::MeshPart>& parts) {
  const glc::MeshSize built = built_size(parts);
  CHECK(predicted.vertices == built.vertices);
  CHECK(predicted.triangles == built.triangles);
}

}  // namespace

TEST_CASE("the size a mesh will have is known before it is built, for every primitive") {
  using glc::Primitive;
  for (const int a : {3, 4, 7, 32})
    for (const int b : {2, 3, 5, 16}) {
      INFO(a << " x " << b);
      for (const Primitive p : {Primitive::triangle_strip, Primitive::triangles})
        check_size(glc::sphere_mesh_size(a, b, p), glc::sphere_mesh(1, a, b, p));
      for (const Primitive p : {Primitive::quad_strip, Primitive::triangles})
        check_size(glc::torus_mesh_size(a, b + 1, p), glc::torus_mesh(1, 0.3, a, b + 1, p));
      for (const Primitive p : {Primitive::triangles, Primitive::quads})
        check_size(glc::grid_mesh_size(a, p), glc::grid_mesh(a, 2, p));
    }
  for (const Primitive p : {Primitive::quads, Primitive::triangles})
    check_size(glc::cube_mesh_size(p), glc::cube_mesh(2, p));
  // The largest allowed mesh is counted without overflow, and without being built.
  CHECK(glc::sphere_mesh_size(1024, 1024, Primitive::triangles).vertices == 3u * 1024 * 2046);
}
