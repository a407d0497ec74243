// Per-fragment arithmetic: interpolation (spec 3.5.1), colour sum (3.9), 8-bit colour and
// 24-bit depth conversion (2.14.9, 2.11.1), depth test LESS (4.1.6).
#include "reference_impl/fragment.h"

#include <catch2/catch.hpp>

namespace glc {
namespace {

WindowVertex<double> at(double x, double y, double z, double w) {
  WindowVertex<double> v;
  v.x = x;
  v.y = y;
  v.z = z;
  v.inv_w = 1 / w;
  return v;
}

TEST_CASE("barycentric coordinates and perspective weights", "[fragment]") {
  const auto a = at(0, 0, 0, 1), b = at(4, 0, 0.5, 3), c = at(0, 4, 1, 1);
  const std::array<const WindowVertex<double>*, 3> tri = {&a, &b, &c};
  const auto abc = barycentric(tri, 2.0, 1.0);
  CHECK(abc[0] == Approx(0.25));
  CHECK(abc[1] == Approx(0.5));
  CHECK(abc[2] == Approx(0.25));
  CHECK(interpolate_depth(tri, abc) == Approx(0.5));
  // Weights a/w_a : b/w_b : c/w_c = 0.25 : 0.5/3 : 0.25, normalized.
  const auto k = perspective_weights(tri, abc);
  const double sum = 0.25 + 0.5 / 3 + 0.25;
  CHECK(k[0] == Approx(0.25 / sum));
  CHECK(k[1] == Approx(0.5 / 3 / sum));
  CHECK(k[0] + k[1] + k[2] == Approx(1));
}

TEST_CASE("colour sum clamps each component and keeps the primary alpha", "[fragment]") {
  const RVec4<double> sum = color_sum<double>({0.75, 0.5, 0, 0.25}, {0.5, 0.25, -0.5, 1});
  CHECK(sum == RVec4<double>(1, 0.75, 0, 0.25));
}

TEST_CASE("8-bit conversion rounds c * 255 to nearest, ties to even", "[fragment]") {
  CHECK(to_unorm8(0.0) == 0);
  CHECK(to_unorm8(1.0) == 255);
  CHECK(to_unorm8(1.5) == 255);
  CHECK(to_unorm8(-0.5) == 0);
  CHECK(to_unorm8(0.5) == 128);      // 127.5: tie, to even
  CHECK(to_unorm8(1.5 / 255) == 2);  // 1.5 -> 2
  CHECK(to_unorm8(2.5 / 255) == 2);  // 2.5 -> 2
  CHECK(to_unorm8(0.2) == 51);
  CHECK(to_unorm8(0.5f) == 128);
  CHECK(to_unorm8(100.49 / 255) == 100);
}

TEST_CASE("24-bit depth: llvmpipe rounds to even, softpipe truncates", "[fragment]") {
  using R = CoverageProfile::DepthRounding;
  CHECK(to_depth24(1.0, R::nearest_even) == 16777215u);
  CHECK(to_depth24(0.0, R::truncate) == 0u);
  CHECK(to_depth24(0.5, R::nearest_even) == 8388608u);  // 8388607.5 -> even
  CHECK(to_depth24(0.5, R::truncate) == 8388607u);
  CHECK(depth_test_less(1, 2));
  CHECK_FALSE(depth_test_less(2, 2));
}

}  // namespace
}  // namespace glc
