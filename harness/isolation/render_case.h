// How every product renders a case on a backend: not at all where the catalog says the backend
// cannot render the case (not_supported, with the reason); else in a worker, a child process
// with a time limit and an address-space bound (isolated_render.h). The CPU reference renders
// there too: its work grows with what the case asks for (bounded by harness/case/work_limits.h,
// but a 8192 x 8192 framebuffer of doubles alone takes 2.5 GiB), and a case must not be able to
// exhaust the memory or the time of the run, the grading or the search that loads it. Never
// throws: an exception becomes a RenderFailure.
#pragma once

#include <optional>
#include <string>

#include "harness/backends/backend.h"
#include "harness/builtins/builtin_readback.h"
#include "harness/case/load_case.h"
#include "reference_impl/coverage_profile.h"

namespace glc {

// One way of rendering a case: a backend name and, for the CPU reference, the coverage
// profile of the Mesa driver it is compared with (CoverageProfile: llvmpipe or softpipe) and
// the split of smooth quads that driver uses on the compared backend's submit path.
struct RenderVariant {
  std::string backend;
  bool softpipe_coverage = false;
  // Set only where the split is not the profile's own (llvmpipe's v0-v2, softpipe's v1-v3), so
  // that one profile has one variant: llvmpipe's coverage with v1-v3 models osmesa@vbo.
  std::optional<QuadDiagonal> smooth_quad_diagonal{};

  // The reference's coverage profile: llvmpipe's or softpipe's, with the split set. Defined here
  // because the worker builds its profile with it: linking render_case.cpp into glconform-worker
  // would bring OpenImageIO and its threads, which the worker's memory bound does not allow.
  CoverageProfile coverage_profile() const {
    CoverageProfile profile =
        softpipe_coverage ? CoverageProfile::softpipe() : CoverageProfile::llvmpipe();
    if (smooth_quad_diagonal) profile.smooth_quad_diagonal = *smooth_quad_diagonal;
    return profile;
  }
  // "reference", "reference[softpipe]", "reference[quads v1-v3]" (llvmpipe's coverage, quads
  // split along v1-v3), "reference[softpipe, quads v0-v2]".
  std::string label() const;
  auto operator<=>(const RenderVariant&) const = default;
};

// The variant of `reference_backend` compared with `compared_with`: where the first is a CPU
// reference, with the coverage rules and the quad split of the reference the catalog says models
// `compared_with` (BackendCatalog::modelling_reference), so coverage differences between drivers
// and paths are not reported as lighting differences; any other backend renders as itself.
RenderVariant modelling_variant(const std::string& reference_backend,
                                const std::string& compared_with);

RenderResult render_variant(const LoadedCase& loaded, const RenderVariant& variant);

// The built-in state probe of the case (harness/builtins/), in a worker under the same bounds.
ReadbackOrFailure probe_builtin_state(const LoadedCase& loaded);

}  // namespace glc
