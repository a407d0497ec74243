// A colour a case says some pixels must have, derived by hand from the spec (a case's
// `expect.probes`, cases/README.md), in GL window coordinates (y up, as scene/image.h stores
// pixels). Data only: the loader builds it (harness/case/), compare/probes.h checks it.
#pragma once

#include <array>
#include <string>

namespace glc {

struct PixelProbe {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // the pixels x0..x1, y0..y1, both ends included
  std::array<int, 4> rgba{};           // 0..255 each
  bool check_alpha = true;             // false for an `rgb` probe
  int tolerance = 1;                   // largest per-channel difference, in LSB, that passes
  std::string why;                     // the one-line derivation, e.g. "0.04 + 0.6 = 0.64 -> 163"
  int line = 0;                        // where the case states it, for messages
};

}  // namespace glc
