// Compiling and linking a vertex + fragment pair. Logs are captured into the result, never
// printed, so they reach the report whole rather than half-way through a progress table.
#pragma once

#include <cstddef>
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

// The most programs cached_program keeps; the least recently used one beyond is deleted.
inline constexpr std::size_t kMaxCachedPrograms = 64;

// build_program, once per pair of sources in this process: a program that linked before is made
// current again instead of being compiled anew. The current context must share its objects with
// the one each cached program was linked in (create_osmesa_context's `shared`). A program's only
// own state is its uniforms; those a program reads are set before every draw (glsl_uniforms.h),
// any other keeps the 0 it was linked with, so a cached program renders as a fresh one does.
// Failures are not cached: their log comes back every time. The caller does not delete the
// program.
ProgramOrFailure cached_program(const GlApi& gl, const ShaderPair& sources);

}  // namespace glc
