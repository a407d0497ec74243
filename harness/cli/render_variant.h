// Turns a planned render into a RenderResult: the CPU reference in-process (pure, thread-safe,
// no driver to crash), every Mesa backend in a child process with a timeout
// (isolated_render.h). Never throws: an exception becomes a RenderFailure.
#pragma once

#include "harness/backends/backend.h"
#include "harness/cli/run_plan.h"

namespace glc {

RenderResult render_variant(const LoadedCase& loaded, const RenderVariant& variant);

}  // namespace glc
