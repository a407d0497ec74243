// The explorer's random numbers: std::mt19937_64, whose output the C++ standard fixes bit for
// bit, with distributions written here, because std::uniform_real_distribution and its
// siblings differ between standard libraries. A seed therefore gives the same scenes with
// libstdc++, libc++ and MSVC's library (docs/explore.md "Reproducing a scene").
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace glc {

class ExploreRng {
 public:
  explicit ExploreRng(std::uint64_t seed) : engine_(seed) {}

  std::uint64_t next() { return engine_(); }
  // [0, 1) with 53 random bits: the top 53 bits of one draw, times 2^-53.
  double unit();
  double uniform(double low, double high) { return low + (high - low) * unit(); }
  // A whole number in [0, n), n >= 1, without modulo bias (rejection of the top remainder).
  std::uint64_t below(std::uint64_t n);
  int between(int low, int high) {  // [low, high]
    return low + static_cast<int>(below(static_cast<std::uint64_t>(high - low + 1)));
  }
  bool chance(double p) { return unit() < p; }
  template <typename T>
  const T& pick(const std::vector<T>& values) {
    return values[below(values.size())];
  }

 private:
  std::mt19937_64 engine_;
};

// The seed of scene `index` of a run started with `seed`: SplitMix64 of both, so scenes of one
// run are independent streams and a scene is reproduced from (seed, index) alone.
std::uint64_t scene_seed(std::uint64_t seed, std::uint64_t index);

}  // namespace glc
