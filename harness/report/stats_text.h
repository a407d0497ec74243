// Comparison statistics as text, one wording for the terminal, JUnit messages and diff.
#pragma once

#include <string>

#include "harness/compare/compare.h"

namespace glc {

// "(r, g, b, a)".
std::string rgba_text(const std::array<std::uint8_t, 4>& rgba);

// "max difference 3 LSB at (5, 2) (GL window coordinates, y up): expected (..), actual (..)".
std::string worst_pixel_text(const CompareStats& stats);

// The whole line: worst pixel; mean, RMSE, PSNR; counts over threshold, excused, undefined.
std::string stats_text(const CompareStats& stats, const Tolerance& tolerance);

// A number as JSON and the report print it: fixed precision, "inf" for infinity.
std::string number_text(double value, int decimals = 4);
// Four significant digits, for means of a few LSB over many pixels (1.526e-05, 0.2500).
std::string significant_text(double value);

}  // namespace glc
