// `glconform stability`: per case, how far the float reference is from the double one (and which
// term of the lighting equation carries the difference, lighting_factors.h), how far each Mesa
// backend is from the double reference of its shading, and whether a NaN or an infinity appears
// anywhere on the way. None may reach the output; where the spec leaves a value undefined the
// reference's undefined mask marks the pixel, and the comparisons leave it out.
#pragma once

#include <string>
#include <vector>

#include "harness/backends/backend.h"
#include "harness/case/load_case.h"
#include "harness/compare/compare.h"
#include "harness/stability/lighting_factors.h"

namespace glc {

// Float against double for one shading of the reference.
struct PrecisionDiff {
  std::string single_backend;  // "reference-float"
  std::string double_backend;  // "reference"
  // Outside either undefined mask; threshold 0: over_threshold counts every differing pixel.
  CompareStats stats;
  long over_1lsb = 0;
  // Pixels the float render marks undefined and the double one does not: float's arithmetic
  // failed (an underflow to 0, a cosine rounded onto the cone) where the spec defines a value.
  long float_only_undefined = 0;
  int float_only_undefined_max = 0;  // the largest difference there, in LSB
  long coverage_only = 0;            // pixels only one of the two renders covers
  // Over pixels both cover and double defines: the largest difference, where, and at the vertex
  // nearest it (per-vertex shading only) each term's effect, largest first.
  PixelPair shading_worst;
  std::vector<TermBlame> blame;
  std::string vertex;  // "draw 0 vertex 5, window (31.5, 32.0)"; empty when not attributed
};

struct BackendDiff {
  std::string backend;
  std::string versus;  // the double reference it is held to: "reference", "reference-phong"...
  std::optional<RenderFailure> failure;
  CompareStats stats;  // threshold 1, no edge excuse
};

// A factor that was NaN or infinite at some vertex.
struct NonFinite {
  std::string term;       // "eye normal", "light 0 att"
  std::string precision;  // "float" or "double"
  long vertices = 0;
  std::string first;  // "draw 0 vertex 3"
};

struct StabilityCase {
  std::string name;
  std::string description;
  int width = 0, height = 0;
  PrecisionDiff fixed_function;  // reference-float vs reference
  PrecisionDiff phong;           // reference-phong-float vs reference-phong
  std::vector<BackendDiff> backends;
  std::vector<NonFinite> nonfinite;
  bool output_finite = true;  // every colour of all four reference renders is finite, in [0, 1]
  long undefined_pixels = 0;  // the double reference's undefined mask
};

// `backends`: the Mesa backends to compare (each in a worker, isolation/render_case.h).
StabilityCase stability_case(const LoadedCase& loaded, const std::vector<std::string>& backends);

// The Mesa backends of the catalog (those that render in a worker).
std::vector<std::string> mesa_backend_names();

}  // namespace glc
