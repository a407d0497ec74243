// A colour a case says some pixels must have, derived by hand from the spec (a case's
// `expect.probes`, cases/README.md), in GL window coordinates (y up, as scene/image.h stores
// pixels). Data only: the loader builds it (harness/case/), compare/probes.h checks it.
#pragma once

#include <array>
#include <string>

namespace glc {

// Which renders a probe's colour holds for. GL lights per vertex (spec 2.14) and interpolates;
// Phong shading (the per-fragment backends) lights every fragment. Where the two agree (the clear
// colour, ambient or emission only, a flat plane under a directional light) a probe holds for
// both; where the interpolation decides the value it holds for one.
enum class ProbeShading {
  any,       // every render
  vertex,    // renders that light per vertex: GL's fixed function and its models
  fragment,  // renders that light per fragment (the per-fragment-lighting capability)
};

struct PixelProbe {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // the pixels x0..x1, y0..y1, both ends included
  std::array<int, 4> rgba{};           // 0..255 each
  bool check_alpha = true;             // false for an `rgb` probe
  int tolerance = 1;                   // largest per-channel difference, in LSB, that passes
  ProbeShading shading = ProbeShading::any;
  std::string why{};  // the one-line derivation, e.g. "0.04 + 0.6 = 0.64 -> 163"
  int line = 0;       // where the case states it, for messages
};

}  // namespace glc
