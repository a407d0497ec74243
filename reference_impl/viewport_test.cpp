// Perspective division, viewport and depth range (spec 2.11, 2.11.1).
#include "reference_impl/viewport.h"

#include <catch2/catch.hpp>

namespace glc {
namespace {

TEST_CASE("clip coordinates to window coordinates", "[viewport]") {
  const Viewport vp{200, 100, 0.25, 0.75};
  ClipVertex<double> v;
  v.position = {-2, 1, 1, 2};  // NDC (-1, 0.5, 0.5)
  v.varyings[3] = 0.125;
  const WindowVertex<double> w = to_window(v, vp);
  CHECK(w.x == 0);
  CHECK(w.y == 75);
  CHECK(w.z == 0.625);  // (f - n)/2 * 0.5 + (n + f)/2
  CHECK(w.inv_w == 0.5);
  CHECK(w.varyings[3] == 0.125);
}

TEST_CASE("the view volume's corners land on the framebuffer's corners and depth range",
          "[viewport]") {
  const Viewport vp{64, 32, 0, 1};
  ClipVertex<float> lo, hi;
  lo.position = {-3, -3, -3, 3};
  hi.position = {3, 3, 3, 3};
  CHECK(to_window(lo, vp).x == 0);
  CHECK(to_window(lo, vp).z == 0);
  CHECK(to_window(hi, vp).x == 64);
  CHECK(to_window(hi, vp).y == 32);
  CHECK(to_window(hi, vp).z == 1);
}

}  // namespace
}  // namespace glc
