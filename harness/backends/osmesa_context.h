// An OSMesa compatibility-profile context (docs/mesa-notes.md "Contexts"). Gallium picks its driver
// from GALLIUM_DRIVER once per process, so the driver asked for here is checked against the
// GL_RENDERER the context reports, never assumed.
#pragma once

#include "harness/backends/gl_context.h"

namespace glc {

enum class GalliumDriver { llvmpipe, softpipe };

const char* gallium_driver_name(GalliumDriver driver);

// A current context whose default framebuffer is width x height; rendering goes to an FBO
// anyway (gl_replay.h). not_supported when libOSMesa is missing, the context cannot be made or
// the process already runs another Gallium driver. A `shared` context shares its objects
// (programs, buffers, display lists) with every other shared context of the process, so a
// program compiled in one render can be used by the next (glsl_backend.cpp); an object a render
// leaves undeleted then outlives that render.
ContextOrFailure create_osmesa_context(GalliumDriver driver, int width, int height,
                                       bool shared = false);

}  // namespace glc
