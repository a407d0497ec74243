// Built-in meshes with per-vertex normals, every polygon counter-clockwise seen from outside (so
// the default front_face ccw makes the outside the front face). A mesh is one or more glBegin
// runs: a sphere as triangle strips is one strip per stack, as gluSphere draws it.
#pragma once

#include <vector>

#include "scene/scene.h"

namespace glc {

struct MeshPart {
  Primitive primitive = Primitive::triangles;
  std::vector<Vertex> vertices;  // colour left at the default; the loader sets the draw's
};

// Centred at the origin, poles on the z axis. primitive: triangle_strip (one per stack) or
// triangles (pole triangles are not emitted twice: the degenerate half of each pole quad is
// dropped).
std::vector<MeshPart> sphere_mesh(double radius, int slices, int stacks, Primitive primitive);

// Axis-aligned, centred at the origin, 24 vertices with face normals. primitive: quads (one part
// of 6 quads) or triangles (12).
std::vector<MeshPart> cube_mesh(double size, Primitive primitive);

// Around the z axis. primitive: quad_strip (one per ring) or triangles.
std::vector<MeshPart> torus_mesh(double major_radius, double minor_radius, int sides, int rings,
                                 Primitive primitive);

// An n x n grid of cells covering [-size/2, size/2]^2 in z = 0, normal +z. primitive: triangles
// (two per cell) or quads.
std::vector<MeshPart> grid_mesh(int n, double size, Primitive primitive);

}  // namespace glc
