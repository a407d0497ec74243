// The reference renderer's entry point: a Scene in, the picture OpenGL 2.1 specifies out.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "reference_impl/coverage_profile.h"
#include "reference_impl/deliberate_mistakes.h"
#include "scene/image.h"
#include "scene/scene.h"

namespace glc {

enum class Precision { double_precision, single_precision };  // Real = double or float
enum class Shading { fixed_function, phong };  // fixed_function: per-vertex lighting + shade_model

struct RenderOptions {
  Precision precision = Precision::double_precision;
  Shading shading = Shading::fixed_function;
  CoverageProfile coverage = CoverageProfile::llvmpipe();
  DeliberateMistakes mistakes{};  // none: OpenGL 2.1. Only a grader's diagnosis sets them.
};

Image render(const Scene& scene, const RenderOptions& options = {});

// The colour buffer render() converts to 8 bits (spec 2.14.9: already clamped to [0, 1]), in
// Image::index order, for checks closer than one 8-bit step.
std::vector<glm::dvec4> render_colors(const Scene& scene, const RenderOptions& options = {});

}  // namespace glc
