// Facing from the window-space signed area and glFrontFace; glCullFace (spec 2.14.1, 3.5.1).
#include "reference_impl/facing.h"

#include <catch2/catch.hpp>

namespace glc {
namespace {

std::vector<WindowVertex<double>> polygon(std::initializer_list<std::pair<double, double>> xy) {
  std::vector<WindowVertex<double>> out;
  for (auto [x, y] : xy) {
    WindowVertex<double> v;
    v.x = x;
    v.y = y;
    out.push_back(v);
  }
  return out;
}

TEST_CASE("signed area of window polygons", "[facing]") {
  CHECK(signed_area(polygon({{0, 0}, {4, 0}, {0, 3}})) == 6);
  CHECK(signed_area(polygon({{0, 0}, {0, 3}, {4, 0}})) == -6);
  CHECK(signed_area(polygon({{0, 0}, {2, 0}, {2, 2}, {0, 2}})) == 4);
}

TEST_CASE("front_face decides which sign is front", "[facing]") {
  CHECK(is_front_facing(6, FrontFace::ccw));
  CHECK_FALSE(is_front_facing(-6, FrontFace::ccw));
  CHECK(is_front_facing(-6, FrontFace::cw));
  CHECK_FALSE(is_front_facing(6, FrontFace::cw));
  CHECK_FALSE(is_front_facing(0, FrontFace::ccw));
  CHECK_FALSE(is_front_facing(0, FrontFace::cw));
}

TEST_CASE("culling front, back, both, or disabled", "[facing]") {
  Enables on;
  on.cull_face = true;
  const Enables off;
  CHECK(is_culled(true, on, Face::front));
  CHECK_FALSE(is_culled(false, on, Face::front));
  CHECK(is_culled(false, on, Face::back));
  CHECK_FALSE(is_culled(true, on, Face::back));
  CHECK(is_culled(true, on, Face::front_and_back));
  CHECK(is_culled(false, on, Face::front_and_back));
  CHECK_FALSE(is_culled(true, off, Face::front_and_back));
  CHECK_FALSE(is_culled(false, off, Face::front_and_back));
}

}  // namespace
}  // namespace glc
