// Fixed-size groups of fragments that the fast path (fast_fragments.h) computes together, one
// array per quantity (structure of arrays). A loop over the lanes of such arrays has a trip
// count known at compile time, which the compiler turns into SIMD instructions; each lane still
// gets exactly the IEEE 754 operations the straightforward path does for that fragment, in the
// same order: SIMD add, multiply, divide and square root are correctly rounded per element like
// their scalar forms, and nothing is reassociated (the build never uses -ffast-math, and no
// flag that changes floating-point results).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace glc {

inline constexpr int kLanes = 16;

template <typename Real>
using Lanes = std::array<Real, kLanes>;
using LaneFlags = std::array<std::uint8_t, kLanes>;

// std::sqrt of every lane. IEEE 754 square root is correctly rounded, so the SIMD instruction
// gives the bits std::sqrt gives; it is spelled out because std::sqrt's errno path (for a
// negative argument) keeps the compiler from vectorizing a loop that calls it.
inline void sqrt_lanes(const Lanes<double>& in, Lanes<double>& out) {
#if defined(__SSE2__)
  for (int i = 0; i < kLanes; i += 2) _mm_storeu_pd(&out[i], _mm_sqrt_pd(_mm_loadu_pd(&in[i])));
#else
  for (int i = 0; i < kLanes; ++i) out[i] = std::sqrt(in[i]);
#endif
}

inline void sqrt_lanes(const Lanes<float>& in, Lanes<float>& out) {
#if defined(__SSE2__)
  for (int i = 0; i < kLanes; i += 4) _mm_storeu_ps(&out[i], _mm_sqrt_ps(_mm_loadu_ps(&in[i])));
#else
  for (int i = 0; i < kLanes; ++i) out[i] = std::sqrt(in[i]);
#endif
}

// std::nearbyint(x) for x >= 0 (or NaN) in the current rounding mode, without the library call:
// below 2^(p-1) (2^52 for double, 2^23 for float) x + 2^(p-1) has no fraction bits left, so the
// addition rounds x to an integer exactly as nearbyint does, and subtracting 2^(p-1) is exact;
// from 2^(p-1) on every value is an integer already. -0 gives +0, which converts to the same
// integer.
template <typename Real>
Real nearbyint_nonnegative(Real x) {
  constexpr Real kNoFraction = Real(1) / std::numeric_limits<Real>::epsilon();
  return x < kNoFraction ? (x + kNoFraction) - kNoFraction : x;
}

}  // namespace glc
