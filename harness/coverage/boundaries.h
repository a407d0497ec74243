// The boundary values of the lighting equation (OpenGL 2.1 section 2.14.1) as coverage rows, and
// whether a draw reaches each one. A value boundary (spot cutoff 90, shininess 128) is reached
// when a lit draw's state holds it where it takes effect; a geometric one (a vertex on the spot
// axis, n . VP_pli changing sign inside a primitive, a light at a vertex) is evaluated in double
// from the draw's vertices, matrices and lights, as the spec transforms them (2.11, 2.11.3,
// 2.14.1). Near-equalities use a relative tolerance of 1e-6: the inputs reach GL rounded to float
// (relative error 6e-8), so within it GL's float arithmetic may fall on either side.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "harness/coverage/coverage_items.h"
#include "scene/scene.h"

namespace glc {

// The boundary rows, in table order (ids "boundary.NAME").
const std::vector<CoverageItem>& boundary_items();

// The ids of the boundary rows `draw` reaches (nothing for an unlit draw, but the vertex colour
// rows, which matter unlit too).
std::set<std::string> boundaries_reached(const Draw& draw);

}  // namespace glc
