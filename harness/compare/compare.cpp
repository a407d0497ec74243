#include "harness/compare/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace glc {
namespace {

int channel_difference(const std::uint8_t* a, const std::uint8_t* b) {
  int d = 0;
  for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int{a[c]} - int{b[c]}));
  return d;
}

// dEQP's position deviation: does some pixel of `image` within `radius` of (x, y) match
// `colour` within the threshold?
bool matches_nearby(const Image& image, int x, int y, int radius, const std::uint8_t* colour,
                    int threshold) {
  for (int ny = std::max(0, y - radius); ny <= std::min(image.height - 1, y + radius); ++ny)
    for (int nx = std::max(0, x - radius); nx <= std::min(image.width - 1, x + radius); ++nx)
      if (channel_difference(image.pixel(nx, ny), colour) <= threshold) return true;
  return false;
}

const std::vector<std::uint8_t>* edge_mask_of(const Image& expected, const Image& actual) {
  if (expected.has_edge_mask()) return &expected.edge_mask;
  if (actual.has_edge_mask()) return &actual.edge_mask;
  return nullptr;
}

bool undefined_at(const Image& image, std::size_t i) {
  return image.has_undefined_mask() && image.undefined_mask[i] != 0;
}

std::array<std::uint8_t, 4> rgba_at(const Image& image, int x, int y) {
  const std::uint8_t* p = image.pixel(x, y);
  return {p[0], p[1], p[2], p[3]};
}

// Excused only when the match holds in both directions, so that a shifted edge is excused but a
// missing or extra primitive is not (dEQP intThresholdPositionDeviationCompare).
bool edge_excuses(const Image& expected, const Image& actual, int x, int y,
                  const Tolerance& tolerance) {
  return matches_nearby(actual, x, y, tolerance.edge, expected.pixel(x, y), tolerance.threshold) &&
         matches_nearby(expected, x, y, tolerance.edge, actual.pixel(x, y), tolerance.threshold);
}

void finish_statistics(CompareStats& s, double sum, double sum_of_squares) {
  const double channels = 4.0 * static_cast<double>(s.compared);
  s.psnr = std::numeric_limits<double>::infinity();  // nothing differs, or nothing compared
  if (channels == 0) return;
  s.mean = sum / channels;
  s.rmse = std::sqrt(sum_of_squares / channels);
  if (s.rmse > 0) s.psnr = 20.0 * std::log10(255.0 / s.rmse);
}

}  // namespace

CompareResult compare(const Image& expected, const Image& actual, const Tolerance& tolerance) {
  CompareResult r;
  if (expected.width != actual.width || expected.height != actual.height) {
    r.verdict = Verdict::size_mismatch;
    return r;
  }
  r.width = expected.width;
  r.height = expected.height;
  const std::size_t n = static_cast<std::size_t>(r.width) * r.height;
  r.difference.assign(n, 0);
  r.error_mask.assign(n, 0);
  r.excused_mask.assign(n, 0);
  r.undefined_mask.assign(n, 0);
  const std::vector<std::uint8_t>* edges = edge_mask_of(expected, actual);
  CompareStats& s = r.stats;
  double sum = 0, sum_of_squares = 0;
  for (int y = 0; y < r.height; ++y) {
    for (int x = 0; x < r.width; ++x) {
      const std::size_t i = expected.index(x, y);
      if (undefined_at(expected, i) || undefined_at(actual, i)) {
        ++s.undefined;
        r.undefined_mask[i] = 1;
        continue;
      }
      ++s.compared;
      const std::uint8_t* e = expected.pixel(x, y);
      const std::uint8_t* a = actual.pixel(x, y);
      for (int c = 0; c < 4; ++c) {
        const double d = std::abs(int{e[c]} - int{a[c]});
        sum += d;
        sum_of_squares += d * d;
      }
      const int d = channel_difference(e, a);
      r.difference[i] = static_cast<std::uint8_t>(d);
      if (d > s.max_difference) {
        s.max_difference = d;
        s.worst = {x, y, rgba_at(expected, x, y), rgba_at(actual, x, y), d};
      }
      if (d <= tolerance.threshold) continue;
      ++s.over_threshold;
      const bool on_edge = edges == nullptr || (*edges)[i] != 0;
      if (tolerance.edge > 0 && on_edge && edge_excuses(expected, actual, x, y, tolerance)) {
        ++s.edge_excused;
        r.excused_mask[i] = 1;
      } else {
        ++s.failing;
        r.error_mask[i] = 1;
      }
    }
  }
  finish_statistics(s, sum, sum_of_squares);
  r.verdict = s.failing > 0 ? Verdict::fail : s.over_threshold > 0 ? Verdict::warn : Verdict::pass;
  return r;
}

long count_coverage_mismatch(const Image& expected, const Image& actual,
                             const std::array<std::uint8_t, 4>& clear) {
  if (expected.width != actual.width || expected.height != actual.height) return -1;
  auto is_clear = [&](const std::uint8_t* p) {
    return p[0] == clear[0] && p[1] == clear[1] && p[2] == clear[2] && p[3] == clear[3];
  };
  long mismatches = 0;
  for (std::size_t i = 0; i + 3 < expected.rgba8.size(); i += 4)
    if (is_clear(&expected.rgba8[i]) != is_clear(&actual.rgba8[i])) ++mismatches;
  return mismatches;
}

const char* verdict_name(Verdict verdict) {
  switch (verdict) {
    case Verdict::pass:
      return "pass";
    case Verdict::warn:
      return "warn";
    case Verdict::fail:
      return "fail";
    case Verdict::size_mismatch:
      return "size mismatch";
  }
  return "?";
}

}  // namespace glc
