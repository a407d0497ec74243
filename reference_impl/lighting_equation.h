// Chooses the evaluator of the lighting equation that a draw's features require (lighting.h).
#pragma once

#include "reference_impl/lighting.h"
#include "scene/features.h"

namespace glc {

// The unlit path when lighting is off, otherwise the equation compiled for exactly this
// combination of two-sided lighting, local viewer, separate specular and specular model.
template <typename Real>
LightingFunction<Real> lighting_function_for(const Features& features);

}  // namespace glc
