// The side channel from an isolated render's child to its parent (isolated_render.h): what the
// PNG cannot carry, i.e. the status, GL_RENDERER, GL_VERSION, the render's seconds and the
// failure message. A small text file, one `key value` line each, the message last and verbatim:
//   status ok|not_supported|gl_error|compile_error|crash|timeout|other
//   renderer llvmpipe (LLVM 15.0.6, 256 bits)
//   version 4.5 (Compatibility Profile) Mesa 22.3.6
//   seconds 0.0123
//   message
//   <any number of lines>
#pragma once

#include <optional>
#include <string>

#include "harness/backends/backend.h"

namespace glc {

const char* failure_kind_name(RenderFailure::Kind kind);  // "gl_error", ...
// The kind in a report's words: "not supported", "GL error", "compile error", "crash",
// "timeout", "error".
const char* failure_kind_text(RenderFailure::Kind kind);

// Writes everything of `result` except the image. Throws std::runtime_error when it cannot.
void write_render_info(const std::string& path, const RenderResult& result);

// Fills everything except the image; nullopt when the file is missing or malformed.
std::optional<RenderResult> read_render_info(const std::string& path);

}  // namespace glc
