// The interface between the per-vertex stages (vertex_stage, lighting: owned by the lighting
// files) and the rest of the pipeline (assembly, clipping, rasterization, per-fragment). Both
// sides are templated on Real (double: the accurate reference; float: the fast one).
#pragma once

#include <glm/glm.hpp>

#include "reference_impl/deliberate_mistakes.h"
#include "reference_impl/geometry.h"
#include "reference_impl/modelled_deviations.h"
#include "scene/scene.h"

namespace glc {

// RVec3<Real> and RVec4<Real> are declared in geometry.h.

// A vertex after the vertex stage (spec 2.11.3): eye-space position and normal, and clip-space
// position for the later stages.
template <typename Real>
struct EyeVertex {
  RVec4<Real> eye_position;   // modelview * object position
  RVec3<Real> eye_normal;     // normal matrix * normal, normalized or rescaled as enabled
  RVec4<Real> clip_position;  // projection * eye_position
  RVec4<Real> color;          // the current colour, as given
  bool undefined = false;     // e.g. a zero-length normal under GL_NORMALIZE
};

// The lit colours of one vertex (spec 2.14.1, 2.14.2): front and back, primary and secondary.
// Without lighting the primary colours are the current colour and the secondary are (0,0,0,1),
// the default current secondary colour (spec 2.14, table 6.5). With lighting the secondary
// colour is (0,0,0,1) unless separate specular is on; its alpha is always 1 (spec 2.14.1), and
// colour sum ignores it (spec 3.9). All four are clamped to [0, 1] (spec 2.14.6). Without
// two-sided lighting the back colours equal the front ones (spec 2.14.1: the front colour is
// used for every polygon), so the rasterizer may select by facing unconditionally.
template <typename Real>
struct LitColors {
  RVec4<Real> front_primary;
  RVec4<Real> front_secondary;
  RVec4<Real> back_primary;
  RVec4<Real> back_secondary;
  bool undefined = false;  // a result the spec leaves undefined (see lighting.h)
};

// Everything per draw that does not depend on the vertex, computed once: matrices, eye-space
// light positions and directions, the features that select which terms run.
template <typename Real>
struct DrawSetup;  // defined in lighting.h

// Build once per draw. `mistakes` and `deviations` (none by default) depart from GL on request
// only.
template <typename Real>
DrawSetup<Real> make_draw_setup(const Draw& draw, const DeliberateMistakes& mistakes = {},
                                const ModelledDeviations& deviations = {});

// Vertex stage (spec 2.11.3): transform one vertex.
template <typename Real>
EyeVertex<Real> transform_vertex(const DrawSetup<Real>& setup, const Vertex& vertex);

// Lighting (spec 2.14.1): light one eye-space point with a given eye-space normal (already
// normalized or not, as the vertex stage left it) and current colour. Used per vertex for
// flat/Gouraud and per fragment, with the interpolated and renormalized normal, for Phong.
template <typename Real>
LitColors<Real> light(const DrawSetup<Real>& setup, const RVec4<Real>& eye_position,
                      const RVec3<Real>& eye_normal, const RVec4<Real>& color);

}  // namespace glc
