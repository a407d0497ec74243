#include "harness/backends/gl_replay.h"

#include <array>
#include <chrono>

#include <glm/gtc/type_ptr.hpp>

#include "harness/backends/framebuffer.h"
#include "harness/backends/gl_state_replay.h"
#include "harness/backends/gl_submit.h"

namespace glc {
namespace {

void clear(const GlApi& gl, const Scene& scene) {
  gl.glDisable(GL_DITHER);  // dithering is allowed by spec 4.1.9 and would add noise
  gl.glViewport(0, 0, scene.width, scene.height);
  gl.glDepthRange(scene.depth_range_near, scene.depth_range_far);
  gl.glClearColor(static_cast<float>(scene.clear_color.r), static_cast<float>(scene.clear_color.g),
                  static_cast<float>(scene.clear_color.b), static_cast<float>(scene.clear_color.a));
  gl.glClearDepth(scene.clear_depth);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

const char* submit_calls(SubmitPath submit) {
  switch (submit) {
    case SubmitPath::arrays:
      return "glDrawArrays";
    case SubmitPath::vbo:
      return "glBufferData/glDrawElements";
    case SubmitPath::immediate:
    case SubmitPath::display_list:
      break;
  }
  return "glBegin/glEnd";
}

// Spec 5.4: the draw's state calls and its glBegin/glEnd compiled into one display list
// (GL_COMPILE, so nothing runs yet), then executed by glCallList. Errors raised while compiling
// are named as such; glGetError itself is never compiled (spec 5.4).
std::optional<RenderFailure> replay_draw_as_list(const GlApi& gl, const Draw& draw,
                                                 const std::string& label,
                                                 const BeforeDraw& before_draw) {
  const GLuint list = gl.glGenLists(1);
  if (list == 0)
    return check_gl_error(gl, label + " glGenLists")
        .value_or(RenderFailure{RenderFailure::Kind::gl_error, label + " glGenLists gave 0"});
  gl.glNewList(list, GL_COMPILE);
  std::optional<RenderFailure> f = replay_draw_state(gl, draw);
  if (!f) {
    send_vertices(gl, draw, SubmitPath::immediate);
    f = check_gl_error(gl, label + " glNewList compiling glBegin/glEnd");
  }
  gl.glEndList();
  if (!f) f = check_gl_error(gl, label + " glEndList");
  if (!f && before_draw) before_draw(gl, draw);
  if (!f) f = check_gl_error(gl, label + " set-up");
  if (!f) {
    gl.glCallList(list);
    f = check_gl_error(gl, label + " glCallList");
  }
  gl.glDeleteLists(list, 1);
  return f;
}

std::optional<RenderFailure> replay_draws(const GlApi& gl, const Scene& scene,
                                          const BeforeDraw& before_draw, SubmitPath submit) {
  for (std::size_t i = 0; i < scene.draws.size(); ++i) {
    const Draw& draw = scene.draws[i];
    const std::string label = "draw " + std::to_string(i);
    if (submit == SubmitPath::display_list) {
      if (auto f = replay_draw_as_list(gl, draw, label, before_draw)) return f;
      continue;
    }
    if (auto f = replay_draw_state(gl, draw)) return f;
    if (before_draw) before_draw(gl, draw);
    if (auto f = check_gl_error(gl, label + " set-up")) return f;
    send_vertices(gl, draw, submit);
    if (auto f = check_gl_error(gl, label + " " + submit_calls(submit))) return f;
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
                          const BeforeDraw& before_draw, SubmitPath submit) {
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
  if (!result.failure) result.failure = replay_draws(gl, scene, before_draw, submit);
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
