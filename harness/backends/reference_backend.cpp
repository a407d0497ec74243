#include "harness/backends/reference_backend.h"

#include <chrono>
#include <exception>
#include <string_view>

#include "reference_impl/render.h"

namespace glc {
namespace {

struct ReferenceVariant {
  std::string_view name;
  Precision precision;
  Shading shading;
  std::string_view renderer;
};

constexpr ReferenceVariant kVariants[] = {
    {"reference", Precision::double_precision, Shading::fixed_function,
     "glconform reference (double, fixed-function)"},
    {"reference-phong", Precision::double_precision, Shading::phong,
     "glconform reference (double, per-fragment Phong)"},
    {"reference-float", Precision::single_precision, Shading::fixed_function,
     "glconform reference (float, fixed-function)"},
    {"reference-phong-float", Precision::single_precision, Shading::phong,
     "glconform reference (float, per-fragment Phong)"},
};

const ReferenceVariant* find_variant(const std::string& name) {
  for (const ReferenceVariant& v : kVariants)
    if (v.name == name) return &v;
  return nullptr;
}

class ReferenceBackend : public Backend {
 public:
  ReferenceBackend(const ReferenceVariant& variant, CoverageProfile coverage,
                   const DeliberateMistakes& mistakes, const ModelledDeviations& deviations)
      : variant_(variant), options_{variant.precision, variant.shading, coverage, mistakes} {
    options_.deviations = deviations;
  }

  std::string name() const override { return std::string(variant_.name); }

  RenderResult render(const Scene& scene) override {
    RenderResult result;
    result.renderer = std::string(variant_.renderer);
    result.version = "OpenGL 2.1 as specified (the CPU reference)";
    const auto start = std::chrono::steady_clock::now();
    try {
      result.image = glc::render(scene, options_);
    } catch (const std::exception& e) {  // e.g. std::bad_alloc: a result to report, not a crash
      result.failure = RenderFailure{RenderFailure::Kind::other, e.what()};
    }
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }

 private:
  const ReferenceVariant& variant_;
  RenderOptions options_;
};

}  // namespace

std::unique_ptr<Backend> make_reference_backend(const std::string& name, CoverageProfile profile,
                                                const DeliberateMistakes& mistakes,
                                                const ModelledDeviations& deviations) {
  const ReferenceVariant* variant = find_variant(name);
  if (!variant) return nullptr;
  return std::make_unique<ReferenceBackend>(*variant, profile, mistakes, deviations);
}

}  // namespace glc
