// An EGL desktop-GL compatibility context made current without a surface; rendering goes to an
// FBO (docs/mesa-notes.md "Contexts"). By default the Mesa surfaceless platform, which is software
// rendering on a machine without a Mesa GPU driver (the isolated child also sets
// LIBGL_ALWAYS_SOFTWARE); with a device index, that device of EGL_EXT_device_enumeration, so a
// machine with a GPU can be asked for its hardware.
#pragma once

#include <optional>

#include "harness/backends/gl_context.h"

namespace glc {

// not_supported (with EGL's reason) when libEGL, the platform, the device or a matching config
// is missing.
ContextOrFailure create_egl_context(std::optional<int> device);

}  // namespace glc
