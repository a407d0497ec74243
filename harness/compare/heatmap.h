// Pictures of a comparison for people: a heatmap (difference magnitude as colour over a dim copy
// of the expected image) and the error mask. Pure functions; png_io writes them.
#pragma once

#include <array>
#include <cstdint>

#include "harness/compare/compare.h"
#include "scene/image.h"

namespace glc {

// t in [0, 1] to a blue - cyan - green - yellow - red ramp (0: blue, 1: red).
std::array<std::uint8_t, 3> heat_colour(double t);

// Differences are coloured by heat_colour(difference / max_difference); pixels that match
// exactly show the expected image's luminance at a quarter, so the shape stays readable; pixels
// excluded as undefined are magenta. Alpha is opaque.
Image heatmap(const Image& expected, const CompareResult& result);

}  // namespace glc
