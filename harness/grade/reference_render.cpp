#include "harness/grade/reference_render.h"

#include "harness/backends/reference_backend.h"

namespace glc {

std::optional<Image> render_reference_in_process(const Scene& scene, const std::string& backend,
                                                 const DeliberateMistakes& mistakes) {
  const auto reference = make_reference_backend(backend, CoverageProfile::llvmpipe(), mistakes);
  if (!reference) return std::nullopt;
  RenderResult result = reference->render(scene);
  return std::move(result.image);
}

}  // namespace glc
