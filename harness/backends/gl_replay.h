// The GL replay every Mesa backend shares (docs/architecture.md "The Scene"): a Scene sent through
// legacy GL calls into an RGBA8 + depth FBO with dithering off, read back with glReadPixels. After
// the replay glGetError must be GL_NO_ERROR, or the render fails with the error named.
#pragma once

#include <functional>

#include "harness/backends/backend.h"
#include "harness/backends/gl_context.h"
#include "scene/backend_names.h"
#include "scene/scene.h"

namespace glc {

// Called after a draw's fixed-function state is sent and before its vertices: the GLSL
// backends set their program's uniforms here.
using BeforeDraw = std::function<void(const GlApi& gl, const Draw& draw)>;

// Renders with whatever program is current (0: fixed function), each draw's geometry sent the
// way `submit` says (gl_submit.h; with display_list each draw's state and geometry are compiled
// into a list, and before_draw runs after glEndList, before glCallList). Fills renderer,
// version and the seconds the replay and read-back took.
RenderResult replay_scene(const GlContext& context, const Scene& scene,
                          const BeforeDraw& before_draw = {},
                          SubmitPath submit = SubmitPath::immediate);

// What the replay sends before a draw's vertices: its fixed-function state (replay_state), then
// its projection and modelview, leaving the modelview matrix mode current. The built-in state
// probe (harness/builtins/) sends the same, so that it reads what the draw's program reads.
std::optional<RenderFailure> replay_draw_state(const GlApi& gl, const Draw& draw);

// A render that failed before or without an image.
inline RenderResult failed_render(RenderFailure failure, std::string renderer = {},
                                  std::string version = {}) {
  RenderResult r;
  r.failure = std::move(failure);
  r.renderer = std::move(renderer);
  r.version = std::move(version);
  return r;
}

// The failure of a Scene GL's fixed function cannot express, or nullopt: GL 2.1 has only the
// half-vector specular term (spec 2.14.1), so a reflection-vector scene is not_supported.
std::optional<RenderFailure> fixed_function_limits(const Scene& scene);

}  // namespace glc
