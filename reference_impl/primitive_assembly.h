// Primitive assembly (OpenGL 2.1 spec 2.6.1): glBegin modes that make polygons, decomposed into
// triangles, each with the provoking vertex whose colour flat shading uses (spec 2.14.7,
// table 2.12). Quads, quad strips and polygons are split the way Mesa's draw module splits
// them (src/gallium/auxiliary/draw/draw_decompose_tmp.h, last-vertex convention), so that
// Gouraud colours inside a quad interpolate over the same two triangles as llvmpipe's; the
// spec (3.5.1) allows any such split for polygons of more than three vertices.
#pragma once

#include <array>
#include <vector>

#include "reference_impl/scene.h"

namespace glc {

struct AssembledTriangle {
  // Indices into the draw's vertex list, in an order that keeps the winding of the primitive
  // they come from: for strips, odd triangles are reordered (spec 2.6.1: "vertices i, i+1,
  // i+2 ... the order alternates"), so facing (spec 2.14.1) stays right.
  std::array<int, 3> vertices{};
  int provoking = 0;  // the vertex whose colour flat shading uses (spec table 2.12)
};

// Incomplete trailing primitives are ignored, as GL ignores them (spec 2.6.1).
std::vector<AssembledTriangle> assemble(Primitive primitive, int vertex_count);

}  // namespace glc
