// Compiling and linking a vertex + fragment pair. Logs are captured into the result, never
// printed, so they reach the report whole rather than half-way through a progress table.
#pragma once

#include <optional>

#include "harness/backends/backend.h"
#include "harness/backends/builtin_shaders.h"
#include "harness/backends/gl_api.h"

namespace glc {

// On success program != 0 and is current (glUseProgram); otherwise a compile_error whose
// message names the stage's file and carries the compiler's or linker's log.
struct ProgramOrFailure {
  GLuint program = 0;
  std::optional<RenderFailure> failure;
};

ProgramOrFailure build_program(const GlApi& gl, const ShaderPair& sources);

}  // namespace glc
