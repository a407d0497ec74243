// The backends that render through Mesa (docs/case-format.md "Backends"). Each creates its context
// per render, replays the Scene (gl_replay.h) and reports GL_RENDERER and GL_VERSION. They run
// in the calling process; isolated_render.h runs them in a child process instead.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "harness/backends/backend.h"
#include "harness/backends/builtin_shaders.h"
#include "harness/backends/osmesa_context.h"
#include "scene/backend_names.h"

namespace glc {

// osmesa (llvmpipe) and osmesa-softpipe: fixed function through OSMesa, the geometry sent the
// way `submit` says (named osmesa@vbo and so on, scene/backend_names.h).
std::unique_ptr<Backend> make_osmesa_backend(GalliumDriver driver,
                                             SubmitPath submit = SubmitPath::immediate);

// egl: fixed function through EGL without a surface; device as in egl_context.h.
std::unique_ptr<Backend> make_egl_backend(std::optional<int> device = std::nullopt,
                                          SubmitPath submit = SubmitPath::immediate);

// glsl-gouraud, glsl-phong, glsl-phong-builtins: harness/shaders/ on OSMesa llvmpipe.
std::unique_ptr<Backend> make_glsl_backend(BuiltinProgram program);

// glsl:VERT,FRAG: a user's pair, read from the files at render time (a missing file is a
// failure of that render, not of the program).
std::unique_ptr<Backend> make_user_glsl_backend(const std::string& vertex_path,
                                                const std::string& fragment_path);

}  // namespace glc
