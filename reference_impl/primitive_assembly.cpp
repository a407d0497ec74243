#include "reference_impl/primitive_assembly.h"

namespace glc {

namespace {

using Triangles = std::vector<AssembledTriangle>;

// Independent triangles: vertices 3i, 3i+1, 3i+2; flat colour from 3i+2 (table 2.12).
void assemble_triangles(int n, Triangles& out) {
  for (int i = 0; i + 2 < n; i += 3) out.push_back({{i, i + 1, i + 2}, i + 2});
}

// Strip triangle i uses i, i+1, i+2; odd ones swap the first two so every triangle has the
// strip's winding (spec 2.6.1). Flat colour from i+2 (table 2.12).
void assemble_strip(int n, Triangles& out) {
  for (int i = 0; i + 2 < n; ++i) {
    if (i % 2 == 0)
      out.push_back({{i, i + 1, i + 2}, i + 2});
    else
      out.push_back({{i + 1, i, i + 2}, i + 2});
  }
}

// Fan triangle i uses 0, i+1, i+2; flat colour from i+2 (table 2.12).
void assemble_fan(int n, Triangles& out) {
  for (int i = 0; i + 2 < n; ++i) out.push_back({{0, i + 1, i + 2}, i + 2});
}

// Quad 4j..4j+3, flat colour from 4j+3 (table 2.12), split along the given diagonal.
void assemble_quads(int n, QuadDiagonal diagonal, Triangles& out) {
  for (int i = 0; i + 3 < n; i += 4) {
    if (diagonal == QuadDiagonal::v1_v3) {
      out.push_back({{i, i + 1, i + 3}, i + 3});
      out.push_back({{i + 1, i + 2, i + 3}, i + 3});
    } else {
      out.push_back({{i, i + 1, i + 2}, i + 3});
      out.push_back({{i, i + 2, i + 3}, i + 3});
    }
  }
}

// Quad-strip quad j has vertices 2j, 2j+1, 2j+3, 2j+2 in polygon order (spec 2.6.1); split
// along 2j -- 2j+3; flat colour from 2j+3 (table 2.12).
void assemble_quad_strip(int n, Triangles& out) {
  for (int i = 0; i + 3 < n; i += 2) {
    out.push_back({{i + 2, i, i + 3}, i + 3});
    out.push_back({{i, i + 1, i + 3}, i + 3});
  }
}

// A polygon is a fan around vertex 0; flat colour from vertex 0 (table 2.12).
void assemble_polygon(int n, Triangles& out) {
  for (int i = 1; i + 1 < n; ++i) out.push_back({{i, i + 1, 0}, 0});
}

}  // namespace

std::vector<AssembledTriangle> assemble(Primitive primitive, int vertex_count,
                                        QuadDiagonal quad_diagonal) {
  Triangles out;
  switch (primitive) {
    case Primitive::triangles:
      assemble_triangles(vertex_count, out);
      break;
    case Primitive::triangle_strip:
      assemble_strip(vertex_count, out);
      break;
    case Primitive::triangle_fan:
      assemble_fan(vertex_count, out);
      break;
    case Primitive::quads:
      assemble_quads(vertex_count, quad_diagonal, out);
      break;
    case Primitive::quad_strip:
      assemble_quad_strip(vertex_count, out);
      break;
    case Primitive::polygon:
      assemble_polygon(vertex_count, out);
      break;
  }
  return out;
}

}  // namespace glc
