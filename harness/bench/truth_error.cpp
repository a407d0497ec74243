#include "harness/bench/truth_error.h"

#include <cmath>

namespace glc {

TruthError truth_error(const GroundTruth& truth, const Image& actual,
                       const std::vector<std::uint8_t>& mesh_covered) {
  TruthError e;
  double sum_sq = 0;
  long over = 0;
  for (int y = 0; y < actual.height; ++y) {
    for (int x = 0; x < actual.width; ++x) {
      const std::size_t i = actual.index(x, y);
      if (truth.covered[i] != mesh_covered[i]) ++e.silhouette_only;
      if (!truth.covered[i] || !mesh_covered[i]) continue;
      ++e.compared;
      const std::uint8_t* px = actual.pixel(x, y);
      double pixel_max = 0;
      for (int c = 0; c < 3; ++c) {
        const double d = std::abs(px[c] - 255 * truth.colors[i][c]);
        sum_sq += d * d;
        pixel_max = std::max(pixel_max, d);
      }
      if (pixel_max > 2) ++over;
      if (pixel_max > e.max_lsb || e.worst_x < 0) {
        e.max_lsb = pixel_max;
        e.worst_x = x;
        e.worst_y = y;
        for (int c = 0; c < 3; ++c) {
          e.worst_actual[c] = px[c];
          e.worst_truth[c] = 255 * truth.colors[i][c];
        }
      }
    }
  }
  if (e.compared > 0) {
    e.rmse_lsb = std::sqrt(sum_sq / (3.0 * e.compared));
    e.share_over_2lsb = static_cast<double>(over) / e.compared;
  }
  return e;
}

}  // namespace glc
