// Which pixels a triangle covers, as a parameter (docs/architecture.md stage 7). The spec (3.5.1)
// requires only that shared edges produce each fragment once; drivers choose the tie rule and the
// sub-pixel grid. Profiles here reproduce the drivers measured in docs/mesa-notes.md.
#pragma once

namespace glc {

// The diagonal along which a quad v0 v1 v2 v3 is split into two triangles.
enum class QuadDiagonal { v0_v2, v1_v3 };

struct CoverageProfile {
  // Sub-pixel bits used to snap window x and y (applied to x - 1/2, y - 1/2 in llvmpipe);
  // 0 means no snapping (exact evaluation).
  int subpixel_bits = 8;
  bool snap_at_pixel_centre_offset = true;  // snap (x - 1/2, y - 1/2) rather than (x, y)
  // Tie rule for a pixel centre exactly on an edge, in GL's y-up window frame.
  enum class FillRule { bottom_left, bottom_right } fill_rule = FillRule::bottom_left;
  // How window z in [0,1] becomes a 24-bit depth value (spec 2.11.1 leaves the rounding to the
  // implementation): llvmpipe rounds to nearest, ties to even; softpipe truncates.
  enum class DepthRounding { nearest_even, truncate } depth_rounding = DepthRounding::nearest_even;
  // The split of a smooth-shaded quad (spec 3.5.1 allows any). Flat-shaded quads are always split
  // along v1-v3, which keeps the provoking vertex v3 in both halves. Measured on Mesa 22.3 with
  // random-coloured convex quads: llvmpipe splits smooth quads along v0-v2 (1,145 of 4,096
  // pixels differ by up to 145 LSB under v1-v3, none under v0-v2), softpipe along v1-v3. That is
  // llvmpipe's split from glBegin/glEnd and glDrawArrays; from glDrawElements and display lists
  // it splits along v1-v3, so the reference modelling those paths sets v1-v3 here (the catalog
  // names the split per driver and path, docs/mesa-notes.md "Submit paths").
  QuadDiagonal smooth_quad_diagonal = QuadDiagonal::v0_v2;

  static CoverageProfile llvmpipe() { return {}; }
  static CoverageProfile softpipe() {
    return {0, false, FillRule::bottom_right, DepthRounding::truncate, QuadDiagonal::v1_v3};
  }
};

}  // namespace glc
