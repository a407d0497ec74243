// The error of a render against the ground truth (ground_truth/ground_truth_render.h), in 8-bit
// steps (LSB) of the exact colour: |actual - 255 c| per channel, R, G and B. Only pixels that
// both the ideal silhouette and the tessellated mesh cover are compared; those that only one of
// them covers are the silhouette's error, counted apart, since no shading method can fix them.
#pragma once

#include <cstdint>
#include <vector>

#include "ground_truth/ground_truth_render.h"
#include "scene/image.h"

namespace glc {

struct TruthError {
  long compared = 0;               // pixels both cover
  long silhouette_only = 0;        // pixels exactly one of them covers
  double rmse_lsb = 0;             // over every channel of every compared pixel
  double max_lsb = 0;              // the largest channel error
  double share_over_2lsb = 0;      // compared pixels with a channel more than 2 LSB off
  int worst_x = -1, worst_y = -1;  // GL window coordinates of the max; -1 when none compared
  int worst_actual[3] = {0, 0, 0};
  double worst_truth[3] = {0, 0, 0};  // 255 c, unrounded
};

// `mesh_covered`: 1 where the tessellated mesh covers the pixel (Image::index order).
// Precondition: the three have the same size.
TruthError truth_error(const GroundTruth& truth, const Image& actual,
                       const std::vector<std::uint8_t>& mesh_covered);

}  // namespace glc
