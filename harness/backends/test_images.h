// What the backend tests measure of a render: a backend's image (the test fails with the
// backend's message when there is none) and how far two images are apart.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <string>

#include <catch2/catch.hpp>

#include "harness/backends/backend.h"

namespace glc::testing {

struct Difference {
  int max = 0;
  int pixels = 0;  // pixels with any channel differing
};

inline Difference difference(const Image& a, const Image& b) {
  Difference d;
  for (std::size_t p = 0; p < a.rgba8.size() / 4; ++p) {
    int here = 0;
    for (int c = 0; c < 4; ++c)
      here = std::max(here, std::abs(a.rgba8[p * 4 + c] - b.rgba8[p * 4 + c]));
    d.max = std::max(d.max, here);
    d.pixels += here > 0;
  }
  return d;
}

inline Image rendered(Backend& backend, const Scene& scene) {
  RenderResult r = backend.render(scene);
  INFO(backend.name() << ": " << (r.failure ? r.failure->message : std::string("ok")));
  REQUIRE(r.image.has_value());
  return *r.image;
}

}  // namespace glc::testing
