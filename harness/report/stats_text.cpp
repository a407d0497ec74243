#include "harness/report/stats_text.h"

#include <cmath>
#include <cstdio>

namespace glc {

std::string rgba_text(const std::array<std::uint8_t, 4>& c) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "(%d, %d, %d, %d)", c[0], c[1], c[2], c[3]);
  return buf;
}

std::string number_text(double value, int decimals) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

std::string significant_text(double value) {
  if (std::isinf(value)) return number_text(value);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", value);
  return buf;
}

std::string worst_pixel_text(const CompareStats& s) {
  if (s.max_difference == 0) return "max difference 0 LSB";
  char buf[96];
  std::snprintf(buf, sizeof buf, "max difference %d LSB at (%d, %d) (GL window coordinates, y up)",
                s.max_difference, s.worst.x, s.worst.y);
  return std::string(buf) + ": expected " + rgba_text(s.worst.expected) + ", actual " +
         rgba_text(s.worst.actual);
}

std::string stats_text(const CompareStats& s, const Tolerance& t) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "; mean %s, RMSE %s, PSNR %s dB; %ld of %ld pixels (%s%%) over threshold %d LSB, "
                "%ld excused on edges (+-%d px), %ld failing, %ld undefined excluded",
                significant_text(s.mean).c_str(), significant_text(s.rmse).c_str(),
                number_text(s.psnr, 2).c_str(), s.over_threshold, s.compared,
                number_text(100 * s.over_threshold_share(), 2).c_str(), t.threshold, s.edge_excused,
                t.edge, s.failing, s.undefined);
  return worst_pixel_text(s) + buf;
}

}  // namespace glc
