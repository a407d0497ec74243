// The lighting equation of spec 2.14.1 for a block of fragments at once (Phong shading on the
// fast path, fast_fragments.h): the same operations as lighting_equation.cpp's evaluator, in the
// same order per fragment, on arrays of lanes (lanes.h). As there, the evaluator is chosen per
// draw from its features (two-sided lighting, local viewer, separate specular, specular model)
// and the loop runs over the enabled lights only, with the attenuation and spot terms only for
// the lights that have them, so that a disabled feature costs nothing. Where a fragment needs
// what the block form does not do (an eye position at infinity; colour material, which makes
// the material vary per fragment), that fragment goes through the straightforward evaluator.
#pragma once

#include "reference_impl/lanes.h"
#include "reference_impl/lighting.h"

namespace glc {

template <typename Real>
struct PhongLanes {
  Lanes<Real> Vx{}, Vy{}, Vz{}, Vw{};  // interpolated eye position V
  Lanes<Real> nx{}, ny{}, nz{};        // the normal, renormalized (render.cpp shade_phong)
  Lanes<Real> cr{}, cg{}, cb{}, ca{};  // interpolated current colour (for colour material)
  LaneFlags undefined{};               // in: what interpolation flagged; out: or the lighting's
  Lanes<Real> r{}, g{}, b{}, a{};      // out: colour sum (spec 3.9) of the face the polygon shows
};

// Lights lanes 0 .. count - 1; `back` selects the back colours (two-sided lighting on a
// back-facing polygon, spec 2.14.1).
template <typename Real>
using BlockLighting = void (*)(const DrawSetup<Real>& setup, PhongLanes<Real>& lanes, int count,
                               bool back);

template <typename Real>
BlockLighting<Real> block_lighting_for(const Features& features);

}  // namespace glc
