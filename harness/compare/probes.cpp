#include "harness/compare/probes.h"

#include <algorithm>
#include <cstdlib>

namespace glc {

ProbeOutcome check_probe(const Image& image, const PixelProbe& probe) {
  ProbeOutcome out;
  if (probe.x0 < 0 || probe.y0 < 0 || probe.x1 >= image.width || probe.y1 >= image.height ||
      probe.x0 > probe.x1 || probe.y0 > probe.y1) {
    out.outside = true;
    return out;
  }
  out.difference = -1;
  const int channels = probe.check_alpha ? 4 : 3;
  for (int y = probe.y0; y <= probe.y1; ++y)
    for (int x = probe.x0; x <= probe.x1; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      int worst = 0;
      for (int c = 0; c < channels; ++c) worst = std::max(worst, std::abs(p[c] - probe.rgba[c]));
      if (worst <= out.difference) continue;
      out.difference = worst;
      out.x = x;
      out.y = y;
      for (int c = 0; c < 4; ++c) out.observed[c] = p[c];
    }
  out.passed = out.difference <= probe.tolerance;
  return out;
}

}  // namespace glc
