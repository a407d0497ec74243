// The reference's framebuffer while a scene is drawn (spec 4: colour, depth), plus the two masks
// the comparer reads: pixels whose value the spec leaves undefined, and pixels near an edge
// whose position the drivers may choose (edge_mask.h). Shared by both render paths.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "reference_impl/coverage_profile.h"
#include "reference_impl/fragment.h"
#include "scene/scene.h"

namespace glc {

// Nothing reads the colour buffer while drawing (no blending), so a render that returns only the
// 8-bit image may keep each colour converted as it is written: the last write to a pixel is
// the colour to_unorm8 would have converted at the end.
enum class KeptColor { real, rgba8 };

template <typename Real>
struct RenderTarget {
  int width = 0, height = 0;
  KeptColor kept = KeptColor::real;
  std::vector<RVec4<Real>> color;   // KeptColor::real: clamped, before conversion to 8 bits
  std::vector<std::uint8_t> rgba8;  // KeptColor::rgba8: the same colours converted (to_unorm8)
  std::vector<std::uint32_t> depth;
  std::vector<std::uint8_t> undefined;
  std::vector<std::uint8_t> edge;
  // Where a fragment whose coverage the spec leaves open may have written depth: a later depth
  // test against it is a tie (fragment.h depth_tie), its outcome undefined.
  std::vector<std::uint8_t> depth_open;

  // glClear of colour and depth (spec 4.2.3): the clear colour clamped to [0, 1], the clear
  // depth converted as window z is (spec 2.11.1).
  RenderTarget(const Scene& scene, const CoverageProfile& profile,
               KeptColor kept_color = KeptColor::real)
      : width(scene.width), height(scene.height), kept(kept_color) {
    const std::size_t n = static_cast<std::size_t>(width) * height;
    const RVec4<Real> clear = clamped(RVec4<Real>(scene.clear_color));
    if (kept == KeptColor::real) {
      color.assign(n, clear);
    } else {
      const std::uint8_t clear8[4] = {to_unorm8(clear.r), to_unorm8(clear.g), to_unorm8(clear.b),
                                      to_unorm8(clear.a)};
      rgba8.resize(n * 4);
      for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 4; ++c) rgba8[i * 4 + c] = clear8[c];
    }
    depth.assign(n, to_depth24(static_cast<Real>(scene.clear_depth), profile.depth_rounding));
    undefined.assign(n, 0);
    edge.assign(n, 0);
    depth_open.assign(n, 0);
  }
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
};

}  // namespace glc
