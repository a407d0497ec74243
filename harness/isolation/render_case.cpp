#include "harness/isolation/render_case.h"

#include <exception>

#include "harness/backends/catalog.h"
#include "harness/isolation/isolated_render.h"

namespace glc {
namespace {

RenderResult failed(RenderFailure::Kind kind, std::string message) {
  RenderResult r;
  r.failure = RenderFailure{kind, std::move(message)};
  return r;
}

}  // namespace

std::string RenderVariant::label() const {
  return softpipe_coverage ? backend + "[softpipe]" : backend;
}

RenderResult render_variant(const LoadedCase& loaded, const RenderVariant& variant) {
  if (std::optional<std::string> why = cannot_render(variant.backend, loaded.expect.reference_only))
    return failed(RenderFailure::Kind::not_supported, *why);
  try {
    WorkerRequest request;
    request.case_path = loaded.path;
    request.backend = variant.backend;
    request.softpipe_coverage = variant.softpipe_coverage;
    return render_isolated(std::move(request));
  } catch (const std::exception& e) {
    return failed(RenderFailure::Kind::other, variant.label() + ": " + e.what());
  }
}

ReadbackOrFailure probe_builtin_state(const LoadedCase& loaded) {
  try {
    return probe_builtin_state_isolated(loaded.path);
  } catch (const std::exception& e) {
    ReadbackOrFailure out;
    out.failure =
        RenderFailure{RenderFailure::Kind::other, std::string("builtin-state: ") + e.what()};
    return out;
  }
}

}  // namespace glc
