// Primitive assembly (OpenGL 2.1 spec 2.6.1): glBegin modes that make polygons, decomposed into
// triangles, each with the provoking vertex whose colour flat shading uses (spec 2.14.7,
// table 2.12). The spec (3.5.1) allows any split of a polygon of more than three vertices;
// quads, quad strips and polygons are split the way llvmpipe splits them, so that smooth colours
// inside a quad interpolate over the same two triangles. Measured against Mesa 22.3 llvmpipe
// (random colours, convex and bow-tie quads): under flat shading a quad is split along the
// diagonal 1-3 (Mesa's draw_decompose_tmp.h, last-vertex convention, keeps vertex 3 in both
// halves), under smooth shading along 0-2; quad strips (diagonal 2j-2j+3) and polygons (a fan
// around vertex 0) are split the same way under both.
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
std::vector<AssembledTriangle> assemble(Primitive primitive, int vertex_count,
                                        ShadeModel shade_model);

}  // namespace glc
