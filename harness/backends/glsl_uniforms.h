// The state GLSL 1.20 has no built-in for (enables, light-model flags, colour material), passed
// to a program as the glc_* uniforms harness/shaders/ff_lighting.glsl declares.
#pragma once

#include "harness/backends/gl_api.h"
#include "scene/state.h"

namespace glc {

// The glc_* uniforms of harness/shaders/ff_lighting.glsl for one draw's state; a program that
// does not declare one (a user's shader) simply does not get it.
void set_state_uniforms(const GlApi& gl, GLuint program, const FixedFunctionState& state);

}  // namespace glc
