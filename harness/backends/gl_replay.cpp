#include "harness/backends/gl_replay.h"

#include <array>
#include <chrono>

#include <glm/gtc/type_ptr.hpp>

#include "harness/backends/framebuffer.h"
#include "harness/backends/gl_state_replay.h"

namespace glc {
namespace {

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

void send_vertices(const GlApi& gl, const Draw& draw) {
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

void clear(const GlApi& gl, const Scene& scene) {
  gl.glDisable(GL_DITHER);  // dithering is allowed by spec 4.1.9 and would add noise
  gl.glViewport(0, 0, scene.width, scene.height);
  gl.glDepthRange(scene.depth_range_near, scene.depth_range_far);
  gl.glClearColor(static_cast<float>(scene.clear_color.r), static_cast<float>(scene.clear_color.g),
                  static_cast<float>(scene.clear_color.b), static_cast<float>(scene.clear_color.a));
  gl.glClearDepth(scene.clear_depth);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

std::optional<RenderFailure> replay_draws(const GlApi& gl, const Scene& scene,
                                          const BeforeDraw& before_draw) {
  for (std::size_t i = 0; i < scene.draws.size(); ++i) {
    const Draw& draw = scene.draws[i];
    if (auto f = replay_draw_state(gl, draw)) return f;
    if (before_draw) before_draw(gl, draw);
    if (auto f = check_gl_error(gl, "draw " + std::to_string(i) + " set-up")) return f;
    send_vertices(gl, draw);
    if (auto f = check_gl_error(gl, "draw " + std::to_string(i) + " glBegin/glEnd")) return f;
  }
  return std::nullopt;
}

}  // namespace

std::optional<RenderFailure> replay_draw_state(const GlApi& gl, const Draw& draw) {
  if (auto f = replay_state(gl, draw.state)) return f;
  load_matrix(gl, GL_PROJECTION, draw.projection);
  load_matrix(gl, GL_MODELVIEW, draw.modelview);
  return std::nullopt;
}

RenderResult replay_scene(const GlContext& context, const Scene& scene,
                          const BeforeDraw& before_draw) {
  const GlApi& gl = context.gl();
  RenderResult result;
  result.renderer = context.renderer();
  result.version = context.version();
  const auto start = std::chrono::steady_clock::now();
  Framebuffer fbo(gl, scene.width, scene.height);
  if (!fbo.error().empty()) {
    result.failure = RenderFailure{RenderFailure::Kind::not_supported, fbo.error()};
    return result;
  }
  clear(gl, scene);
  result.failure = check_gl_error(gl, "framebuffer set-up and glClear");
  if (!result.failure) result.failure = replay_draws(gl, scene, before_draw);
  if (result.failure) return result;
  Image image = fbo.read();
  result.failure = check_gl_error(gl, "glReadPixels");
  if (!result.failure) result.image = std::move(image);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::optional<RenderFailure> fixed_function_limits(const Scene& scene) {
  for (const Draw& d : scene.draws)
    if (d.specular_model == SpecularModel::reflection)
      return RenderFailure{RenderFailure::Kind::not_supported,
                           "the scene asks for the reflection-vector specular term; GL 2.1 "
                           "lighting has only the half-vector one (spec 2.14.1)"};
  return std::nullopt;
}

}  // namespace glc
