// Built-in meshes with per-vertex normals, every polygon counter-clockwise seen from outside (so
// the default front_face ccw makes the outside the front face). A mesh is one or more glBegin
// runs: a sphere as triangle strips is one strip per stack, as gluSphere draws it.
#pragma once

#include <cstdint>
#include <vector>

#include "scene/scene.h"

namespace glc {

// What a mesh will hold, known before it is built (harness/case/work_limits.h): its vertices,
// and the triangles GL assembles from its parts.
struct MeshSize {
  std::uint64_t vertices = 0;
  std::uint64_t triangles = 0;
};

struct MeshPart {
  Primitive primitive = Primitive::triangles;
  std::vector<Vertex> vertices;  // colour left at the default; the loader sets the draw's
};

// Centred at the origin, poles on the z axis. primitive: triangle_strip (one per stack) or
// triangles (pole triangles are not emitted twice: the degenerate half of each pole quad is
// dropped).
std::vector<MeshPart> sphere_mesh(double radius, int slices, int stacks, Primitive primitive);
MeshSize sphere_mesh_size(int slices, int stacks, Primitive primitive);

// Axis-aligned, centred at the origin, 24 vertices with face normals. primitive: quads (one part
// of 6 quads) or triangles (12).
std::vector<MeshPart> cube_mesh(double size, Primitive primitive);
MeshSize cube_mesh_size(Primitive primitive);

// Around the z axis. primitive: quad_strip (one per ring) or triangles.
std::vector<MeshPart> torus_mesh(double major_radius, double minor_radius, int sides, int rings,
                                 Primitive primitive);
MeshSize torus_mesh_size(int sides, int rings, Primitive primitive);

// An n x n grid of cells covering [-size/2, size/2]^2 in z = 0, normal +z. primitive: triangles
// (two per cell) or quads.
std::vector<MeshPart> grid_mesh(int n, double size, Primitive primitive);
MeshSize grid_mesh_size(int n, Primitive primitive);

}  // namespace glc
