// Primitive assembly (OpenGL 2.1 spec 2.6.1): glBegin modes that make polygons, decomposed into
// triangles, each with the provoking vertex whose colour flat shading uses (spec 2.14.7,
// table 2.12). The spec (3.5.1) allows any split of a polygon of more than three vertices; the
// splits here are Mesa's, so that smooth colours inside a quad interpolate over the same two
// triangles: quads along the diagonal the caller gives (CoverageProfile::smooth_quad_diagonal,
// v1-v3 under flat shading), quad strips along 2j - 2j+3 and polygons as a fan around vertex 0
// (measured on Mesa 22.3 llvmpipe and softpipe, flat and smooth).
#pragma once

#include <array>
#include <vector>

#include "reference_impl/coverage_profile.h"
#include "scene/scene.h"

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
                                        QuadDiagonal quad_diagonal);

}  // namespace glc
