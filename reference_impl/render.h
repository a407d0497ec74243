// The reference renderer's entry point: a Scene in, the picture OpenGL 2.1 specifies out.
#pragma once

#include "reference_impl/coverage_profile.h"
#include "reference_impl/image.h"
#include "reference_impl/scene.h"

namespace glc {

enum class Precision { double_precision, single_precision };  // Real = double or float
enum class Shading { fixed_function, phong };  // fixed_function: per-vertex lighting + shade_model

struct RenderOptions {
  Precision precision = Precision::double_precision;
  Shading shading = Shading::fixed_function;
  CoverageProfile coverage = CoverageProfile::llvmpipe();
};

Image render(const Scene& scene, const RenderOptions& options = {});

}  // namespace glc
