// The `expect:` block of a case: what must agree with what, and how closely (docs/case-format.md).
#pragma once

#include <string>
#include <vector>

#include "scene/pixel_probe.h"

namespace glc {

struct Comparison {
  std::string expected = "reference";
  std::string actual;
  int threshold = 1;  // per-channel LSB
  int edge = 1;       // position-deviation excuse radius on edge pixels, in pixels
};

struct KnownDeviation {
  std::string backend;
  std::string reason;
  std::string evidence;
};

struct Expectations {
  bool explicit_compare = false;  // false: default comparisons apply
  std::vector<Comparison> compare;
  std::vector<KnownDeviation> known_deviations;
  // Capabilities the backend under test must have (catalog.h kCapabilities); a comparison
  // whose actual backend lacks one is not supported, with the reason.
  std::vector<std::string> require;
  // Some draw uses `specular_model: reflection`, which GL and Mesa's fixed function never do
  // (they use the half vector, spec 2.14.1): only reference backends, and user shaders
  // (glsl:VERT,FRAG) written for that model, can render the case; compare only those.
  bool reference_only = false;
  // expect.probes: checked on every image the case's comparisons render (compare/probes.h).
  std::vector<PixelProbe> probes;
};

}  // namespace glc
