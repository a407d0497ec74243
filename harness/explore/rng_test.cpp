#include "harness/explore/rng.h"

#include <catch2/catch.hpp>

namespace glc {
namespace {

TEST_CASE("the explorer's engine is std::mt19937_64, whose outputs the standard fixes") {
  // C++ standard [rand.predef]: the 10000th output of a default-seeded mt19937_64.
  ExploreRng rng(5489);
  std::uint64_t x = 0;
  for (int i = 0; i < 10000; ++i) x = rng.next();
  CHECK(x == 9981545732273789042ull);
}

TEST_CASE("the distributions are written here and stay in range") {
  ExploreRng rng(7);
  for (int i = 0; i < 10000; ++i) {
    const double u = rng.unit();
    CHECK((u >= 0 && u < 1));
    const std::uint64_t b = rng.below(3);
    CHECK(b < 3);
    const int k = rng.between(-2, 2);
    CHECK((k >= -2 && k <= 2));
  }
  CHECK(rng.below(1) == 0);
  // unit() is the top 53 bits of one draw: the first value of seed 5489 is fixed.
  ExploreRng a(5489);
  CHECK(a.unit() == static_cast<double>(14514284786278117030ull >> 11) * 0x1.0p-53);
}

TEST_CASE("scene seeds differ between scenes and between runs") {
  CHECK(scene_seed(1, 0) != scene_seed(1, 1));
  CHECK(scene_seed(1, 0) != scene_seed(2, 0));
  CHECK(scene_seed(1, 5) == scene_seed(1, 5));
}

}  // namespace
}  // namespace glc
