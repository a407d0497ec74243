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

RenderResult render_in_process(const Scene& scene, const RenderVariant& v) {
  std::unique_ptr<Backend> backend = make_backend(BackendRequest{
      v.backend, v.softpipe_coverage ? CoverageProfile::softpipe() : CoverageProfile::llvmpipe()});
  if (!backend)
    return failed(RenderFailure::Kind::not_supported, v.backend + " is not a known backend");
  return backend->render(scene);
}

}  // namespace

std::string RenderVariant::label() const {
  return softpipe_coverage ? backend + "[softpipe]" : backend;
}

RenderResult render_variant(const LoadedCase& loaded, const RenderVariant& variant) {
  if (std::optional<std::string> why = cannot_render(variant.backend, loaded.expect.reference_only))
    return failed(RenderFailure::Kind::not_supported, *why);
  try {
    if (needs_isolation(variant.backend)) return render_isolated(loaded.path, variant.backend);
    return render_in_process(loaded.scene, variant);
  } catch (const std::exception& e) {
    return failed(RenderFailure::Kind::other, variant.label() + ": " + e.what());
  }
}

}  // namespace glc
