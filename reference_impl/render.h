// The reference renderer's entry point: a Scene in, the picture OpenGL 2.1 specifies out.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "reference_impl/coverage_profile.h"
#include "reference_impl/deliberate_mistakes.h"
#include "reference_impl/modelled_deviations.h"
#include "scene/image.h"
#include "scene/scene.h"

namespace glc {

enum class Precision { double_precision, single_precision };  // Real = double or float
enum class Shading { fixed_function, phong };  // fixed_function: per-vertex lighting + shade_model

// Which implementation of the per-fragment stages runs (docs/fast-reference.md). Both give the
// same bits for every scene: `straightforward` is the readable one, written stage by stage from
// the spec (render.cpp); `fast` does the same operations in the same order per pixel on blocks
// of fragments, with the lighting specialised on the draw's features (fast_fragments.h).
enum class RenderPath { fast, straightforward };

struct RenderOptions {
  Precision precision = Precision::double_precision;
  Shading shading = Shading::fixed_function;
  CoverageProfile coverage = CoverageProfile::llvmpipe();
  DeliberateMistakes mistakes{};  // none: OpenGL 2.1. Only a grader's diagnosis sets them.
  RenderPath path = RenderPath::fast;
  // None: OpenGL 2.1. Only explore's explanation of a disagreement sets them; they run on the
  // straightforward path, whatever `path` says.
  ModelledDeviations deviations{};
};

Image render(const Scene& scene, const RenderOptions& options = {});

// The colour buffer render() converts to 8 bits (spec 2.14.9: already clamped to [0, 1]), in
// Image::index order, for checks closer than one 8-bit step.
std::vector<glm::dvec4> render_colors(const Scene& scene, const RenderOptions& options = {});

}  // namespace glc
