#include "harness/case/meshes.h"

#include <cmath>
#include <numbers>

namespace glc {
namespace {

constexpr double kTau = 2 * std::numbers::pi;

Vertex vertex(const glm::dvec3& position, const glm::dvec3& normal) {
  Vertex v;
  v.position = glm::dvec4(position, 1.0);
  v.normal = normal;
  return v;
}

// A quad a, b, c, d (counter-clockwise) as triangles a b c and a c d, keeping its winding.
void add_quad_as_triangles(std::vector<Vertex>& out, const Vertex& a, const Vertex& b,
                           const Vertex& c, const Vertex& d) {
  out.insert(out.end(), {a, b, c, a, c, d});
}

void add_quad(std::vector<Vertex>& out, Primitive primitive, const Vertex& a, const Vertex& b,
              const Vertex& c, const Vertex& d) {
  if (primitive == Primitive::quads)
    out.insert(out.end(), {a, b, c, d});
  else
    add_quad_as_triangles(out, a, b, c, d);
}

// Polar angle theta from +z (stack), azimuth phi from +x towards +y (slice).
Vertex sphere_vertex(double radius, double theta, double phi) {
  const glm::dvec3 n{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                     std::cos(theta)};
  return vertex(radius * n, n);
}

// Counts in 64 bits: a mesh's divisions are checked against kMaxMeshDivisions, their products
// against the work limits.
std::uint64_t u64(int n) {
  return static_cast<std::uint64_t>(n);
}

}  // namespace

MeshSize sphere_mesh_size(int slices, int stacks, Primitive primitive) {
  if (primitive == Primitive::triangle_strip)  // a strip of 2 (slices + 1) vertices per stack
    return {u64(stacks) * 2 * (u64(slices) + 1), u64(stacks) * 2 * u64(slices)};
  const std::uint64_t triangles = u64(slices) * (2 * u64(stacks) - 2);  // none twice at a pole
  return {3 * triangles, triangles};
}

MeshSize cube_mesh_size(Primitive primitive) {
  return {primitive == Primitive::quads ? 24u : 36u, 12};
}

MeshSize torus_mesh_size(int sides, int rings, Primitive primitive) {
  const std::uint64_t triangles = 2 * u64(sides) * u64(rings);
  if (primitive == Primitive::quad_strip)  // a strip of 2 (sides + 1) vertices per ring
    return {u64(rings) * 2 * (u64(sides) + 1), triangles};
  return {3 * triangles, triangles};
}

MeshSize grid_mesh_size(int n, Primitive primitive) {
  const std::uint64_t cells = u64(n) * u64(n);
  return {cells * (primitive == Primitive::quads ? 4 : 6), 2 * cells};
}

std::vector<MeshPart> sphere_mesh(double radius, int slices, int stacks, Primitive primitive) {
  std::vector<MeshPart> parts;
  MeshPart triangles{Primitive::triangles, {}};
  for (int j = 0; j < stacks; ++j) {
    const double upper = std::numbers::pi * j / stacks;
    const double lower = std::numbers::pi * (j + 1) / stacks;
    MeshPart strip{Primitive::triangle_strip, {}};
    for (int i = 0; i <= slices; ++i) {
      const double phi = kTau * (i % slices) / slices;
      strip.vertices.push_back(sphere_vertex(radius, upper, phi));
      strip.vertices.push_back(sphere_vertex(radius, lower, phi));
    }
    if (primitive == Primitive::triangle_strip) {
      parts.push_back(std::move(strip));
      continue;
    }
    // Strip vertices 2i (upper) and 2i + 1 (lower): the cell upper_i, lower_i, lower_i+1,
    // upper_i+1 has one degenerate half at a pole, which is left out.
    const std::vector<Vertex>& v = strip.vertices;
    for (int i = 0; i < slices; ++i) {
      const Vertex& a = v[2 * i];
      const Vertex& b = v[2 * i + 1];
      const Vertex& c = v[2 * i + 3];
      const Vertex& d = v[2 * i + 2];
      if (j != 0) triangles.vertices.insert(triangles.vertices.end(), {a, b, d});
      if (j != stacks - 1) triangles.vertices.insert(triangles.vertices.end(), {d, b, c});
    }
  }
  if (primitive == Primitive::triangles) parts.push_back(std::move(triangles));
  return parts;
}

std::vector<MeshPart> cube_mesh(double size, Primitive primitive) {
  struct FaceFrame {
    glm::dvec3 normal, u, v;  // u x v = normal, so (-u-v, u-v, u+v, -u+v) is counter-clockwise
  };
  const FaceFrame faces[] = {
      {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}},
  };
  const double h = size / 2;
  MeshPart part{primitive, {}};
  for (const FaceFrame& f : faces) {
    const glm::dvec3 c = h * f.normal;
    const auto corner = [&](double su, double sv) {
      return vertex(c + h * (su * f.u + sv * f.v), f.normal);
    };
    add_quad(part.vertices, primitive, corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1));
  }
  return {part};
}

std::vector<MeshPart> torus_mesh(double major_radius, double minor_radius, int sides, int rings,
                                 Primitive primitive) {
  // Ring angle phi about z, side angle theta about the tube's centre line.
  const auto at = [&](int ring, int side) {
    const double phi = kTau * (ring % rings) / rings;
    const double theta = kTau * (side % sides) / sides;
    const glm::dvec3 n{std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi),
                       std::sin(theta)};
    const glm::dvec3 centre{major_radius * std::cos(phi), major_radius * std::sin(phi), 0};
    return vertex(centre + minor_radius * n, n);
  };
  std::vector<MeshPart> parts;
  MeshPart triangles{Primitive::triangles, {}};
  for (int i = 0; i < rings; ++i) {
    if (primitive == Primitive::triangles) {
      for (int j = 0; j < sides; ++j)
        add_quad_as_triangles(triangles.vertices, at(i, j), at(i + 1, j), at(i + 1, j + 1),
                              at(i, j + 1));
      continue;
    }
    // Quad strip vertices 2j, 2j + 1 are ring i and i + 1 at side j (spec 2.6.1: the quad of
    // strip vertices 2j, 2j + 1, 2j + 3, 2j + 2 is then counter-clockwise from outside).
    MeshPart strip{Primitive::quad_strip, {}};
    for (int j = 0; j <= sides; ++j) {
      strip.vertices.push_back(at(i, j));
      strip.vertices.push_back(at(i + 1, j));
    }
    parts.push_back(std::move(strip));
  }
  if (primitive == Primitive::triangles) parts.push_back(std::move(triangles));
  return parts;
}

std::vector<MeshPart> grid_mesh(int n, double size, Primitive primitive) {
  const auto at = [&](int i, int j) {
    const double x = size * (static_cast<double>(i) / n - 0.5);
    const double y = size * (static_cast<double>(j) / n - 0.5);
    return vertex({x, y, 0}, {0, 0, 1});
  };
  MeshPart part{primitive, {}};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      add_quad(part.vertices, primitive, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
  return {part};
}

}  // namespace glc
