// Probing pixels for values derived by hand, in the manner of piglit's piglit_probe_pixel_rgba
// and piglit_probe_rect_rgba: an expected colour at a pixel or over a rectangle, within a
// per-channel tolerance, in GL window coordinates (y up, docs/case-format.md "Images").
#pragma once

#include <array>

#include "scene/image.h"
#include "scene/pixel_probe.h"

namespace glc {

// What a probe found: the first pixel (in scan order) with the largest difference.
struct ProbeOutcome {
  bool passed = false;
  int x = 0, y = 0;
  std::array<int, 4> observed{};
  int difference = 0;    // the largest per-channel difference over the probed pixels
  bool outside = false;  // the probe does not fit the image (the image's size differs)
};

ProbeOutcome check_probe(const Image& image, const PixelProbe& probe);

}  // namespace glc
