// How every product renders a case on a backend: not at all where the catalog says the backend
// cannot render the case (not_supported, with the reason); else in a worker, a child process
// with a time limit and an address-space bound (isolated_render.h). The CPU reference renders
// there too: its work grows with what the case asks for (bounded by harness/case/work_limits.h,
// but a 8192 x 8192 framebuffer of doubles alone takes 2.5 GiB), and a case must not be able to
// exhaust the memory or the time of the run, the grading or the search that loads it. Never
// throws: an exception becomes a RenderFailure.
#pragma once

#include <string>

#include "harness/backends/backend.h"
#include "harness/builtins/builtin_readback.h"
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

// The built-in state probe of the case (harness/builtins/), in a worker under the same bounds.
ReadbackOrFailure probe_builtin_state(const LoadedCase& loaded);

}  // namespace glc
