// How every product renders a case on a backend: not at all where the catalog says the backend
// cannot render the case (not_supported, with the reason); the CPU reference in this process
// (pure, thread-safe, no driver to crash); every Mesa backend in a child process with a
// timeout (isolated_render.h). Never throws: an exception becomes a RenderFailure.
#pragma once

#include <string>

#include "harness/backends/backend.h"
#include "harness/case/load_case.h"

namespace glc {

// One way of rendering a case: a backend name and, for the CPU reference, the coverage
// profile of the Mesa driver it is compared with (CoverageProfile: llvmpipe or softpipe).
struct RenderVariant {
  std::string backend;
  bool softpipe_coverage = false;

  // "reference", or "reference[softpipe]" when the coverage profile is not the default.
  std::string label() const;
  auto operator<=>(const RenderVariant&) const = default;
};

RenderResult render_variant(const LoadedCase& loaded, const RenderVariant& variant);

}  // namespace glc
