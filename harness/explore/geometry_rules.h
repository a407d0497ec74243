// Scenes whose picture the spec leaves open are not judged: spec 2.6.1 (Polygons) guarantees
// only convex polygons ("If a specified polygon is nonconvex when projected onto the window,
// then the rendered polygon need only lie within the convex hull of the projected vertices"),
// and a quadrilateral is a polygon in this respect, so a non-convex or degenerate quad, quad
// strip cell or polygon may be drawn either way and is no disagreement. Spec 3.5.1 also lets the
// inside of such a polygon take any convex combination of its vertices' values: the reference
// models each driver's split of a whole one (reference_impl/coverage_profile.h), not how a
// driver triangulates what clipping leaves of a smooth-shaded one, so those are not judged
// either. Nor is a face that lies in the near or far clip plane, which spec 2.12 keeps but a GL
// computing in its own precision may clip. The generator and the minimizer both consult this
// rule.
#pragma once

#include <string>

#include "scene/scene.h"

namespace glc {

// Why some face lies in the near or far clip plane, or some polygon of more than three
// vertices is not convex in window space (zero-area ones aside, which draw nothing), or has a
// vertex at clip w <= 0, where window space is not defined before clipping, or is
// smooth-shaded and clipped; empty when none is.
std::string open_polygon_reason(const Scene& scene);

}  // namespace glc
