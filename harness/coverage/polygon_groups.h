// The polygons a glBegin mode makes of n vertices, as lists of vertex indices in submission order
// (spec 2.6.1): what a boundary that lies "inside a primitive" is evaluated over. Quads and quad
// strips stay whole quadrilaterals and a polygon stays whole, since which diagonal splits them is
// the rasterizer's business, not the lighting's.
#pragma once

#include <cstddef>
#include <vector>

#include "scene/scene.h"

namespace glc {

std::vector<std::vector<std::size_t>> polygon_groups(Primitive primitive, std::size_t n);

}  // namespace glc
