// The GL side of the built-in state probe (docs/builtin-state.md): a Scene's draws replayed
// as the GLSL backends replay them (gl_replay.h), and at each draw, where its vertices would
// go, a program that writes every built-in member (builtin_members.h) into one texel of a
// GL_RGBA32F framebuffer, read back as GL_FLOAT. A float render target and glReadPixels of
// GL_FLOAT copy a float unchanged, so a value that is one ulp off reads one ulp off.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "harness/backends/backend.h"
#include "harness/backends/gl_context.h"
#include "scene/scene.h"

namespace glc {

using BuiltinTexel = std::array<float, 4>;

// What the GL held at each draw: draws[d][i] is member i of builtin_members() at draw d.
struct BuiltinReadback {
  std::vector<std::vector<BuiltinTexel>> draws{};
  std::string renderer{};  // GL_RENDERER
  std::string version{};   // GL_VERSION
};

struct ReadbackOrFailure {
  std::optional<BuiltinReadback> readback{};
  std::optional<RenderFailure> failure{};
};

// Under GL_COLOR_MATERIAL the material follows the current colour, which the replay sets per
// vertex; at the probe the current colour is the draw's first vertex colour, sent with
// glColor4f before the probe's points (docs/builtin-state.md "Colour material").
ReadbackOrFailure read_builtin_state(const GlContext& context, const Scene& scene);

// In an OSMesa llvmpipe context of its own.
ReadbackOrFailure read_builtin_state(const Scene& scene);

}  // namespace glc
