// Pure comparison of two images under a per-channel tolerance (docs/architecture.md "compare/"), in
// the manner of dEQP's tcuImageCompare: thresholds in LSB, statistics, an error mask, and a
// position-deviation excuse on edge pixels. Nothing here reads or writes files.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "scene/image.h"

namespace glc {

struct Tolerance {
  int threshold = 1;  // largest per-channel absolute difference, in LSB, that still matches
  int edge = 1;       // radius in pixels of the edge excuse; 0 disables it
};

// One pixel of both images, in GL window coordinates (y up, docs/case-format.md "Images").
struct PixelPair {
  int x = 0;
  int y = 0;
  std::array<std::uint8_t, 4> expected{};
  std::array<std::uint8_t, 4> actual{};
  int difference = 0;  // largest per-channel absolute difference
};

struct CompareStats {
  int max_difference = 0;
  PixelPair worst;          // the first pixel (in scan order) with max_difference
  double mean = 0;          // mean absolute difference per channel over compared pixels
  double rmse = 0;          // root mean square difference per channel over compared pixels
  double psnr = 0;          // 20 log10(255 / rmse); infinite when the images are identical
  long compared = 0;        // pixels outside the undefined mask
  long undefined = 0;       // pixels excluded because the spec leaves them undefined
  long over_threshold = 0;  // compared pixels with difference > threshold
  long edge_excused = 0;    // of those, excused by the position-deviation check
  long failing = 0;         // over_threshold - edge_excused
  // Pixels that one image covers and the other leaves at the clear colour: coverage
  // disagreement apart from shading. -1 when not computed (no clear colour known).
  long coverage_mismatch = -1;

  double failing_share() const { return compared ? static_cast<double>(failing) / compared : 0; }
  double over_threshold_share() const {
    return compared ? static_cast<double>(over_threshold) / compared : 0;
  }
};

// pass: nothing over the threshold; warn: pixels over the threshold, every one excused on an
// edge; fail: some pixel over the threshold and not excused; size_mismatch: nothing compared.
enum class Verdict { pass, warn, fail, size_mismatch };

struct CompareResult {
  Verdict verdict = Verdict::pass;
  CompareStats stats;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> difference;    // per pixel, GL window order: largest channel difference
  std::vector<std::uint8_t> error_mask;    // per pixel: 1 where the pixel fails
  std::vector<std::uint8_t> excused_mask;  // per pixel: 1 where the edge check excused it
  std::vector<std::uint8_t> undefined_mask;  // per pixel: 1 where nothing was compared
};

// Edge pixels are those of expected's edge mask, or of actual's when expected has none; with no
// mask on either side every pixel may be excused (dEQP applies its position deviation to all).
// Pixels in either image's undefined mask are not compared.
CompareResult compare(const Image& expected, const Image& actual, const Tolerance& tolerance);

const char* verdict_name(Verdict verdict);

// Pixels where exactly one of the two images holds `clear` (all four channels): one side drew
// there and the other did not. With GL's default clear colour (0, 0, 0, 0) and opaque
// materials, a drawn pixel always differs from the clear colour in alpha.
long count_coverage_mismatch(const Image& expected, const Image& actual,
                             const std::array<std::uint8_t, 4>& clear);

}  // namespace glc
