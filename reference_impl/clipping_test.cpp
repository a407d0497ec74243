// Clipping in homogeneous coordinates (spec 2.12, 2.14.8).
#include "reference_impl/clipping.h"

#include <catch2/catch.hpp>

namespace glc {
namespace {

ClipVertex<double> vertex(double x, double y, double z, double w, double red) {
  ClipVertex<double> v;
  v.position = {x, y, z, w};
  v.varyings[0] = red;
  return v;
}

TEST_CASE("a triangle inside the view volume is unchanged", "[clipping]") {
  const std::vector<ClipVertex<double>> tri = {vertex(0, 0, 0, 1, 0), vertex(1, 0, 0, 1, 0.5),
                                               vertex(0, 1, 0.5, 1, 1)};
  const auto out = clip_polygon(tri);
  REQUIRE(out.size() == 3);
  for (int i = 0; i < 3; ++i) CHECK(out[i].position == tri[i].position);
}

TEST_CASE("crossing the near plane: new vertices on z = -w, attributes with the same t",
          "[clipping]") {
  // Vertex 0 is behind the near plane (z < -w); edges 0-1 and 2-0 cross it.
  const std::vector<ClipVertex<double>> tri = {vertex(0, 0, -3, 1, 0), vertex(0.5, 0, 0, 1, 1),
                                               vertex(0, 0.5, 0, 1, 1)};
  const auto out = clip_polygon(tri);
  REQUIRE(out.size() == 4);
  int on_plane = 0;
  for (const auto& v : out) {
    if (v.position.z != -v.position.w) continue;
    ++on_plane;
    // z goes -3 -> 0 while red goes 0 -> 1, so z = -1 is t = 2/3 of the way: red = 2/3.
    CHECK(v.varyings[0] == Approx(2.0 / 3).epsilon(1e-15));
  }
  CHECK(on_plane == 2);
}

TEST_CASE("a triangle entirely behind the eye is removed", "[clipping]") {
  // Behind the eye every w_c < 0; z_c <= w_c fails for all three (2 > -1), so nothing is left.
  const std::vector<ClipVertex<double>> tri = {vertex(0, 0, 2, -1, 0), vertex(1, 0, 2, -1, 0),
                                               vertex(0, 1, 2, -1, 0)};
  CHECK(clip_polygon(tri).empty());
}

TEST_CASE("a shared edge gets the same new vertex from both sides", "[clipping]") {
  const auto a = vertex(0.3, 0.1, -4, 1, 0.25), b = vertex(-0.2, 0.4, 0.5, 1, 0.75);
  const auto c = vertex(0.6, 0.6, 0.2, 1, 0), d = vertex(-0.6, -0.5, 0.3, 1, 1);
  const auto left = clip_polygon<double>({a, b, c});
  const auto right = clip_polygon<double>({b, a, d});
  int shared = 0;
  for (const auto& u : left)
    for (const auto& v : right)
      if (u.position == v.position && u.varyings == v.varyings) ++shared;
  CHECK(shared >= 2);  // b and the new vertex on edge a-b
}

TEST_CASE("x and y are clipped at the view volume", "[clipping]") {
  // Edge (-3, 0) - (0, 0.5) leaves through x = -w at t = 2/3 from (0, 0.5): y = 1/3.
  const std::vector<ClipVertex<double>> wide = {vertex(-3, 0, 0, 1, 0), vertex(0, 0.5, 0, 1, 0),
                                                vertex(0, -0.5, 0, 1, 0)};
  const auto out = clip_polygon(wide);
  REQUIRE(out.size() == 4);
  int on_plane = 0;
  for (const auto& v : out) {
    CHECK(v.position.x >= -v.position.w);
    if (v.position.x != -1) continue;
    ++on_plane;
    CHECK(std::abs(v.position.y) == Approx(1.0 / 3));
  }
  CHECK(on_plane == 2);
}

}  // namespace
}  // namespace glc
