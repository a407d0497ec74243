#include "harness/backends/gl_submit.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace glc {
namespace {

std::array<float, 4> to_float(const glm::dvec4& v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z),
          static_cast<float>(v.w)};
}

void send_immediate(const GlApi& gl, const Draw& draw) {
  gl.glBegin(gl_primitive(draw.primitive));
  for (const Vertex& v : draw.vertices) {
    // glColor before glVertex: with GL_COLOR_MATERIAL the colour updates the material the
    // vertex is lit with (spec 2.14.3).
    gl.glColor4f(static_cast<float>(v.color.r), static_cast<float>(v.color.g),
                 static_cast<float>(v.color.b), static_cast<float>(v.color.a));
    gl.glNormal3f(static_cast<float>(v.normal.x), static_cast<float>(v.normal.y),
                  static_cast<float>(v.normal.z));
    gl.glVertex4f(static_cast<float>(v.position.x), static_cast<float>(v.position.y),
                  static_cast<float>(v.position.z), static_cast<float>(v.position.w));
  }
  gl.glEnd();
}

// One vertex as the vbo path interleaves it: position (4), normal (3), colour (4).
struct InterleavedVertex {
  std::array<float, 4> position{};
  std::array<float, 3> normal{};
  std::array<float, 4> color{};
};
static_assert(sizeof(InterleavedVertex) == 11 * sizeof(float));

void enable_arrays(const GlApi& gl) {
  gl.glEnableClientState(GL_VERTEX_ARRAY);
  gl.glEnableClientState(GL_NORMAL_ARRAY);
  gl.glEnableClientState(GL_COLOR_ARRAY);
}

void disable_arrays(const GlApi& gl) {
  gl.glDisableClientState(GL_VERTEX_ARRAY);
  gl.glDisableClientState(GL_NORMAL_ARRAY);
  gl.glDisableClientState(GL_COLOR_ARRAY);
}

// Spec 2.8: vertex arrays in client memory, as course code writes them, then DrawArrays.
void send_arrays(const GlApi& gl, const Draw& draw) {
  std::vector<float> positions, normals, colors;
  for (const Vertex& v : draw.vertices) {
    const std::array<float, 4> p = to_float(v.position);
    const std::array<float, 4> c = to_float(v.color);
    positions.insert(positions.end(), p.begin(), p.end());
    normals.insert(normals.end(), {static_cast<float>(v.normal.x), static_cast<float>(v.normal.y),
                                   static_cast<float>(v.normal.z)});
    colors.insert(colors.end(), c.begin(), c.end());
  }
  enable_arrays(gl);
  gl.glVertexPointer(4, GL_FLOAT, 0, positions.data());
  gl.glNormalPointer(GL_FLOAT, 0, normals.data());
  gl.glColorPointer(4, GL_FLOAT, 0, colors.data());
  gl.glDrawArrays(gl_primitive(draw.primitive), 0, static_cast<GLsizei>(draw.vertices.size()));
  disable_arrays(gl);
}

// Spec 2.9: the same arrays read from buffer objects, the pointers being offsets into them.
void send_vbo(const GlApi& gl, const Draw& draw) {
  std::vector<InterleavedVertex> vertices;
  for (const Vertex& v : draw.vertices)
    vertices.push_back({to_float(v.position),
                        {static_cast<float>(v.normal.x), static_cast<float>(v.normal.y),
                         static_cast<float>(v.normal.z)},
                        to_float(v.color)});
  std::vector<GLuint> indices(draw.vertices.size());
  std::iota(indices.begin(), indices.end(), GLuint{0});
  std::array<GLuint, 2> buffers{};
  gl.glGenBuffers(2, buffers.data());
  gl.glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  gl.glBufferData(GL_ARRAY_BUFFER,
                  static_cast<GLsizeiptr>(vertices.size() * sizeof(InterleavedVertex)),
                  vertices.data(), GL_STATIC_DRAW);
  gl.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
  gl.glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(GLuint)),
                  indices.data(), GL_STATIC_DRAW);
  enable_arrays(gl);
  const auto offset = [](std::size_t bytes) {
    return reinterpret_cast<const void*>(static_cast<std::uintptr_t>(bytes));
  };
  constexpr GLsizei stride = sizeof(InterleavedVertex);
  gl.glVertexPointer(4, GL_FLOAT, stride, offset(offsetof(InterleavedVertex, position)));
  gl.glNormalPointer(GL_FLOAT, stride, offset(offsetof(InterleavedVertex, normal)));
  gl.glColorPointer(4, GL_FLOAT, stride, offset(offsetof(InterleavedVertex, color)));
  gl.glDrawElements(gl_primitive(draw.primitive), static_cast<GLsizei>(indices.size()),
                    GL_UNSIGNED_INT, offset(0));
  disable_arrays(gl);
  gl.glBindBuffer(GL_ARRAY_BUFFER, 0);
  gl.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  gl.glDeleteBuffers(2, buffers.data());
}

}  // namespace

GLenum gl_primitive(Primitive p) {
  switch (p) {
    case Primitive::triangles:
      return GL_TRIANGLES;
    case Primitive::triangle_strip:
      return GL_TRIANGLE_STRIP;
    case Primitive::triangle_fan:
      return GL_TRIANGLE_FAN;
    case Primitive::quads:
      return GL_QUADS;
    case Primitive::quad_strip:
      return GL_QUAD_STRIP;
    case Primitive::polygon:
      return GL_POLYGON;
  }
  return GL_TRIANGLES;
}

void send_vertices(const GlApi& gl, const Draw& draw, SubmitPath path) {
  switch (path) {
    case SubmitPath::arrays:
      return send_arrays(gl, draw);
    case SubmitPath::vbo:
      return send_vbo(gl, draw);
    case SubmitPath::immediate:
    case SubmitPath::display_list:
      return send_immediate(gl, draw);
  }
}

}  // namespace glc
