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
  std::string rules = softpipe_coverage ? "softpipe" : "";
  if (smooth_quad_diagonal)
    rules += std::string(rules.empty() ? "" : ", ") + "quads " +
             (*smooth_quad_diagonal == QuadDiagonal::v0_v2 ? "v0-v2" : "v1-v3");
  return rules.empty() ? backend : backend + "[" + rules + "]";
}

RenderVariant modelling_variant(const std::string& reference_backend,
                                const std::string& compared_with) {
  const CatalogRow* row = find_backend(reference_backend);
  if (!row || row->kind != BackendKind::reference || !find_backend(compared_with))
    return {reference_backend};
  const ModellingReference m = modelling_reference(compared_with);
  RenderVariant v{reference_backend, m.softpipe_coverage};
  if (m.smooth_quad_diagonal != v.coverage_profile().smooth_quad_diagonal)
    v.smooth_quad_diagonal = m.smooth_quad_diagonal;
  return v;
}

RenderResult render_variant(const LoadedCase& loaded, const RenderVariant& variant) {
  if (std::optional<std::string> why = cannot_render(variant.backend, loaded.expect.reference_only))
    return failed(RenderFailure::Kind::not_supported, *why);
  try {
    WorkerRequest request;
    request.case_path = loaded.path;
    request.backend = variant.backend;
    request.softpipe_coverage = variant.softpipe_coverage;
    request.smooth_quad_diagonal = variant.smooth_quad_diagonal;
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
