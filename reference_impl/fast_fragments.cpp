// Each step names the function of fragment.h or render.cpp whose operations it repeats, with
// the same operands in the same order.
#include "reference_impl/fast_fragments.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <type_traits>

namespace glc {
namespace {

// Slots of ClipVertex::varyings, as render.cpp lays them out.
constexpr int kFrontPrimary = 0, kFrontSecondary = 4, kBackPrimary = 8, kBackSecondary = 12;
constexpr int kEyePosition = 0, kEyeNormal = 4, kCurrentColor = 8;

// to_depth24 (spec 2.11.1: z_w (2^24 - 1), rounded by the profile's rule).
template <typename Real>
std::uint32_t depth24(Real z, CoverageProfile::DepthRounding rounding) {
  const Real scaled = clamp01(z) * Real(16777215);
  const Real rounded = rounding == CoverageProfile::DepthRounding::nearest_even
                           ? nearbyint_nonnegative(scaled)
                           : std::floor(scaled);
  return static_cast<std::uint32_t>(rounded);
}

// to_unorm8: round fl(clamp(c) * 255) to nearest, ties to even (spec 2.14.9). For s in
// [0, 255], s + 2^(p-1) rounds s to the integer nearbyint gives (nearbyint_nonnegative), which
// then is the low byte of the sum's significand. A NaN, which no colour reaches (lighting clamps
// it to 0), is given 0, as x86-64's conversion of NaN to an integer gives.
template <typename Real>
std::uint8_t unorm8(Real c) {
  using Bits = std::conditional_t<sizeof(Real) == 8, std::uint64_t, std::uint32_t>;
  constexpr Real kNoFraction = Real(1) / std::numeric_limits<Real>::epsilon();
  const Real s = clamp01(c) * Real(255);
  return static_cast<std::uint8_t>(std::bit_cast<Bits>((s == s ? s : Real(0)) + kNoFraction));
}

}  // namespace

// The write of fragment() (render.cpp): the colour, or its 8-bit conversion, and the undefined
// flag.
template <typename Real>
void FastFragments<Real>::write(std::size_t at, Real r, Real g, Real b, Real a, bool undefined) {
  if (target_.kept == KeptColor::real) {
    target_.color[at] = RVec4<Real>(r, g, b, a);
  } else {
    std::uint8_t* out = &target_.rgba8[at * 4];
    out[0] = unorm8(r);
    out[1] = unorm8(g);
    out[2] = unorm8(b);
    out[3] = unorm8(a);
  }
  target_.undefined[at] = undefined ? 1 : 0;
}

template <typename Real>
FastFragments<Real>::FastFragments(const FastDraw<Real>& draw, RenderTarget<Real>& target)
    : draw_(draw),
      target_(target),
      lighting_(draw.phong ? block_lighting_for<Real>(draw.setup->features) : nullptr),
      row_(static_cast<std::size_t>(std::max(target.width, 1))) {}

template <typename Real>
void FastFragments<Real>::draw(const FastTriangle<Real>& triangle,
                               const TriangleCoverage& coverage) {
  if (coverage.empty()) return;
  const PixelBox box = coverage.bounds(target_.width, target_.height);
  const bool integer_grid = coverage.integer_grid(target_.width, target_.height);
  block_.count = 0;
  auto add = [&](int x, int y) {
    block_.x[block_.count] = x;
    block_.y[block_.count] = y;
    if (++block_.count == kLanes) flush(triangle);
  };
  // Rows bottom first, each left to right, as rasterize_triangle visits them.
  for (int y = box.y0; y <= box.y1; ++y) {
    if (integer_grid) {
      const PixelRun run = coverage.covered_run(y, box.x0, box.x1);
      for (int x = run.first; x <= run.last; ++x) add(x, y);
      continue;
    }
    coverage.cover_row(y, box.x0, box.x1, row_.data());
    for (int x = box.x0; x <= box.x1; ++x)
      if (row_[x - box.x0]) add(x, y);
  }
  if (block_.count > 0) flush(triangle);
}

template <typename Real>
void FastFragments<Real>::flush(const FastTriangle<Real>& t) {
  const WindowVertex<Real>& a = *t.vertices[0];
  const WindowVertex<Real>& b = *t.vertices[1];
  const WindowVertex<Real>& c = *t.vertices[2];
  const int count = block_.count;
  block_.count = 0;
  // barycentric(): each sub-triangle's doubled area over the whole's (spec 3.5.1), at the pixel
  // centre (x + 1/2, y + 1/2).
  const Real whole = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  Lanes<Real> la, lb, lc;
  for (int i = 0; i < kLanes; ++i) {
    const Real x = Real(block_.x[i]) + Real(0.5);
    const Real y = Real(block_.y[i]) + Real(0.5);
    la[i] = ((b.x - x) * (c.y - y) - (b.y - y) * (c.x - x)) / whole;
    lb[i] = ((x - a.x) * (c.y - a.y) - (y - a.y) * (c.x - a.x)) / whole;
    lc[i] = Real(1) - la[i] - lb[i];
  }
  // The depth test (spec 4.1.6, GL_LESS) on window z interpolated without perspective
  // correction (spec 3.5.1, interpolate_depth); the fragments that pass are kept, in order.
  std::array<std::size_t, kLanes> at{};
  std::array<Lanes<Real>, 3> abc{};  // of the fragments kept, in order
  int n = 0;
  for (int i = 0; i < count; ++i) {
    const std::size_t p = target_.index(block_.x[i], block_.y[i]);
    bool tie = false;
    if (draw_.depth_test) {
      const std::uint32_t z =
          depth24(la[i] * a.z + lb[i] * b.z + lc[i] * c.z, draw_.depth_rounding);
      tie = depth_tie(z, target_.depth[p]) || target_.depth_open[p] != 0;
      if (!depth_test_less(z, target_.depth[p])) {
        if (tie) target_.undefined[p] = 1;  // as render.cpp: a GL may have kept it
        continue;
      }
      target_.depth[p] = z;
    }
    kept_tie_[n] = tie ? 1 : 0;
    at[n] = p;
    abc[0][n] = la[i];
    abc[1][n] = lb[i];
    abc[2][n++] = lc[i];
  }
  if (n == 0) return;
  if (draw_.flat) {
    const RVec4<Real>& f = t.flat_color;
    for (int j = 0; j < n; ++j) write(at[j], f.r, f.g, f.b, f.a, t.flat_undefined || kept_tie_[j]);
    return;
  }
  // perspective_weights() (spec 3.5.1): q_i = abc_i / w_i, k_i = q_i / (q_a + q_b + q_c).
  std::array<Lanes<Real>, 3> k{};
  for (int j = 0; j < kLanes; ++j) {
    const Real q0 = abc[0][j] * a.inv_w, q1 = abc[1][j] * b.inv_w, q2 = abc[2][j] * c.inv_w;
    const Real sum = q0 + q1 + q2;
    k[0][j] = q0 / sum;
    k[1][j] = q1 / sum;
    k[2][j] = q2 / sum;
  }
  if (draw_.phong)
    shade_phong(t, k, n, at);
  else
    shade_gouraud(t, k, n, at);
}

// shade() of per-vertex shading: the colour sum (spec 3.9) of the interpolated primary and
// secondary colours of the face the polygon shows.
template <typename Real>
void FastFragments<Real>::shade_gouraud(const FastTriangle<Real>& t,
                                        const std::array<Lanes<Real>, 3>& k, int count,
                                        const std::array<std::size_t, kLanes>& at) {
  const WindowVertex<Real>& a = *t.vertices[0];
  const WindowVertex<Real>& b = *t.vertices[1];
  const WindowVertex<Real>& c = *t.vertices[2];
  const int primary = t.back_colors ? kBackPrimary : kFrontPrimary;
  const int secondary = t.back_colors ? kBackSecondary : kFrontSecondary;
  const bool undefined = a.undefined || b.undefined || c.undefined;
  std::array<Lanes<Real>, 4> sum;
  for (int ch = 0; ch < 3; ++ch) {
    const int p = primary + ch, s = secondary + ch;
    for (int j = 0; j < kLanes; ++j) {
      const Real vp = k[0][j] * a.varyings[p] + k[1][j] * b.varyings[p] + k[2][j] * c.varyings[p];
      const Real vs = k[0][j] * a.varyings[s] + k[1][j] * b.varyings[s] + k[2][j] * c.varyings[s];
      sum[ch][j] = clamp01(vp + vs);
    }
  }
  const int pa = primary + 3;
  for (int j = 0; j < kLanes; ++j)
    sum[3][j] =
        clamp01(k[0][j] * a.varyings[pa] + k[1][j] * b.varyings[pa] + k[2][j] * c.varyings[pa]);
  for (int j = 0; j < count; ++j)
    write(at[j], sum[0][j], sum[1][j], sum[2][j], sum[3][j], undefined || kept_tie_[j]);
}

// shade_phong(): the interpolated normal renormalized, then the lighting equation at the
// interpolated eye position (spec 2.14.1), on the block.
template <typename Real>
void FastFragments<Real>::shade_phong(const FastTriangle<Real>& t,
                                      const std::array<Lanes<Real>, 3>& k, int count,
                                      const std::array<std::size_t, kLanes>& at) {
  const WindowVertex<Real>& a = *t.vertices[0];
  const WindowVertex<Real>& b = *t.vertices[1];
  const WindowVertex<Real>& c = *t.vertices[2];
  PhongLanes<Real>& l = phong_lanes_;
  auto interpolate = [&](int slot, Lanes<Real>& out) {
    for (int j = 0; j < kLanes; ++j)
      out[j] = k[0][j] * a.varyings[slot] + k[1][j] * b.varyings[slot] + k[2][j] * c.varyings[slot];
  };
  interpolate(kEyePosition, l.Vx);
  interpolate(kEyePosition + 1, l.Vy);
  interpolate(kEyePosition + 2, l.Vz);
  interpolate(kEyePosition + 3, l.Vw);
  interpolate(kEyeNormal, l.nx);
  interpolate(kEyeNormal + 1, l.ny);
  interpolate(kEyeNormal + 2, l.nz);
  if (draw_.flat_current_color) {
    for (int j = 0; j < kLanes; ++j) {
      l.cr[j] = t.current_color.r;
      l.cg[j] = t.current_color.g;
      l.cb[j] = t.current_color.b;
      l.ca[j] = t.current_color.a;
    }
  } else {
    interpolate(kCurrentColor, l.cr);
    interpolate(kCurrentColor + 1, l.cg);
    interpolate(kCurrentColor + 2, l.cb);
    interpolate(kCurrentColor + 3, l.ca);
  }
  const std::uint8_t undefined = a.undefined || b.undefined || c.undefined ? 1 : 0;
  Lanes<Real> squared, length;
  for (int j = 0; j < kLanes; ++j)
    squared[j] = l.nx[j] * l.nx[j] + l.ny[j] * l.ny[j] + l.nz[j] * l.nz[j];
  sqrt_lanes(squared, length);
  if (draw_.unnormalized_interpolated_normal) {
    // The deliberate mistake: n as interpolated.
    for (int j = 0; j < kLanes; ++j) l.undefined[j] = undefined | (length[j] > Real(0) ? 0 : 1);
  } else {
    // A zero normal has no direction; it is lit as the zero normal, and flagged.
    for (int j = 0; j < kLanes; ++j) {
      const bool nonzero = length[j] > Real(0);
      const Real qx = l.nx[j] / length[j], qy = l.ny[j] / length[j], qz = l.nz[j] / length[j];
      l.nx[j] = nonzero ? qx : l.nx[j];
      l.ny[j] = nonzero ? qy : l.ny[j];
      l.nz[j] = nonzero ? qz : l.nz[j];
      l.undefined[j] = undefined | (nonzero ? 0 : 1);
    }
  }
  lighting_(*draw_.setup, l, count, t.back_colors);
  for (int j = 0; j < count; ++j)
    write(at[j], l.r[j], l.g[j], l.b[j], l.a[j], l.undefined[j] || kept_tie_[j]);
}

template class FastFragments<float>;
template class FastFragments<double>;

}  // namespace glc
