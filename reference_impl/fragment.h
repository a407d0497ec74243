// What happens to one fragment (OpenGL 2.1 spec 3.5.1, 3.9, 2.14.9, 2.11.1, 4.1.6): its
// attributes interpolated from the triangle's vertices, the colour sum, the conversion of a
// colour and of window z to the framebuffer's fixed-point formats, and the depth test.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "reference_impl/coverage_profile.h"
#include "reference_impl/viewport.h"

namespace glc {

// Barycentric coordinates (a, b, c) of window point (x, y) in triangle (p_a, p_b, p_c), each the
// ratio of a sub-triangle's area to the whole (spec 3.5.1). Evaluated on the unsnapped window
// positions, as llvmpipe's attribute setup does; only coverage uses the snapped grid.
template <typename Real>
std::array<Real, 3> barycentric(const std::array<const WindowVertex<Real>*, 3>& v, Real x, Real y);

// Perspective-correct weights (spec 3.5.1): f = (a f_a / w_a + b f_b / w_b + c f_c / w_c) /
// (a / w_a + b / w_b + c / w_c). The returned weights multiply f_a, f_b, f_c and sum to 1.
template <typename Real>
std::array<Real, 3> perspective_weights(const std::array<const WindowVertex<Real>*, 3>& v,
                                        const std::array<Real, 3>& abc);

// Window z is interpolated without perspective correction (spec 3.5.1: z_w = a z_a + b z_b +
// c z_c).
template <typename Real>
Real interpolate_depth(const std::array<const WindowVertex<Real>*, 3>& v,
                       const std::array<Real, 3>& abc);

template <typename Real>
Real clamp01(Real c) {
  return std::clamp(c, Real(0), Real(1));
}

// Spec 2.14.6: lit colours are clamped to [0, 1] before rasterization.
template <typename Real>
RVec4<Real> clamped(const RVec4<Real>& c) {
  return {clamp01(c.r), clamp01(c.g), clamp01(c.b), clamp01(c.a)};
}

// Colour sum (spec 3.9): primary + secondary, each component clamped to [0, 1]. Alpha is the
// primary's (the secondary colour has no alpha in the sum).
template <typename Real>
RVec4<Real> color_sum(const RVec4<Real>& primary, const RVec4<Real>& secondary) {
  return {clamp01(primary.r + secondary.r), clamp01(primary.g + secondary.g),
          clamp01(primary.b + secondary.b), clamp01(primary.a)};
}

// Float to 8-bit unsigned normalized (spec 2.14.9: c (2^8 - 1), rounded): clamp to [0, 1], then
// round fl(c * 255) to nearest, ties to even, in the precision of the computation
// (docs/mesa-notes.md: llvmpipe's rule for lit colours, glColor and glClear alike).
template <typename Real>
std::uint8_t to_unorm8(Real c) {
  return static_cast<std::uint8_t>(std::nearbyint(clamp01(c) * Real(255)));
}

// Window z in [0, 1] to the 24-bit depth buffer (spec 2.11.1: z_w (2^24 - 1)); the rounding is
// the profile's.
template <typename Real>
std::uint32_t to_depth24(Real z, CoverageProfile::DepthRounding rounding) {
  const Real scaled = clamp01(z) * Real(16777215);
  const Real rounded = rounding == CoverageProfile::DepthRounding::nearest_even
                           ? std::nearbyint(scaled)
                           : std::floor(scaled);
  return static_cast<std::uint32_t>(rounded);
}

// glDepthFunc(GL_LESS), the initial depth function (spec 4.1.6): pass when the incoming value
// is less than the stored one.
inline bool depth_test_less(std::uint32_t incoming, std::uint32_t stored) {
  return incoming < stored;
}

// Depths this close (in units of 2^-24) compare either way in a GL: window z is interpolated in
// the implementation's precision (spec 2.1.1: "accurate to about 1 part in 10^5"; llvmpipe uses
// float, whose plane equation and conversion each round by about one unit near z = 1), and two
// primitives covering a pixel at one depth (coplanar draws, a silhouette) are not required to
// produce the same value (the invariance rules of appendix A are for one primitive). A depth test
// between such depths makes the pixel undefined; a later fragment decided clearly makes it
// defined again.
inline constexpr std::uint32_t kDepthTieUnits = 4;

inline bool depth_tie(std::uint32_t incoming, std::uint32_t stored) {
  return (incoming > stored ? incoming - stored : stored - incoming) <= kDepthTieUnits;
}

}  // namespace glc
