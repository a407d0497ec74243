// Scenes whose picture the spec leaves open are not judged: spec 2.6.1 (Polygons) guarantees
// only convex polygons ("If a specified polygon is nonconvex when projected onto the window,
// then the rendered polygon need only lie within the convex hull of the projected vertices"),
// and a quadrilateral is a polygon in this respect, so a non-convex or degenerate quad, quad
// strip cell or polygon may be drawn either way and is no disagreement. The generator and the
// minimizer both consult this rule.
#pragma once

#include <string>

#include "scene/scene.h"

namespace glc {

// Why some polygon of more than three vertices is not convex in window space (zero-area ones
// aside, which draw nothing), or has a vertex at clip w <= 0, where window space is not
// defined before clipping; empty when every one is convex.
std::string open_polygon_reason(const Scene& scene);

}  // namespace glc
