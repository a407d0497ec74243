// Sends a FixedFunctionState to GL with the legacy calls, every parameter of every light and
// both materials each time, so that nothing a previous draw left behind leaks into the next.
#pragma once

#include <optional>

#include "harness/backends/backend.h"
#include "harness/backends/gl_api.h"
#include "scene/state.h"

namespace glc {

// Leaves the modelview matrix mode current. A failure is a gl_error naming the call group and
// the error glGetError reported after it, e.g. "glLightfv/glLightf(GL_LIGHT3): GL_INVALID_VALUE".
std::optional<RenderFailure> replay_state(const GlApi& gl, const FixedFunctionState& state);

// glMatrixMode(mode), then glLoadMatrixf of m rounded to float.
void load_matrix(const GlApi& gl, GLenum mode, const glm::dmat4& m);

// glGetError after `what`; GL keeps one error flag per kind, so it is drained completely.
std::optional<RenderFailure> check_gl_error(const GlApi& gl, const std::string& what);

}  // namespace glc
