#include "harness/report/record.h"

namespace glc {

std::string CaseInfo::folder() const {
  const std::size_t slash = name.rfind('/');
  return slash == std::string::npos ? "cases" : name.substr(0, slash);
}

namespace {

std::string colour(const std::array<int, 4>& c, bool alpha) {
  std::string out =
      "(" + std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]);
  if (alpha) out += ", " + std::to_string(c[3]);
  return out + ")";
}

std::string point(int x, int y) {
  return "(" + std::to_string(x) + ", " + std::to_string(y) + ")";
}

}  // namespace

std::string ProbeRecord::text() const {
  const PixelProbe& p = probe;
  const bool one_pixel = p.x0 == p.x1 && p.y0 == p.y1;
  std::string where =
      one_pixel ? "at " + point(p.x0, p.y0) : "over " + point(p.x0, p.y0) + "-" + point(p.x1, p.y1);
  std::string t = "probe " + where + " on " + variant + ": ";
  if (outcome.outside) return t + "outside the image; why: " + p.why;
  t += "expected " + colour(p.rgba, p.check_alpha) + ", observed " +
       colour(outcome.observed, p.check_alpha);
  if (!one_pixel) t += " at " + point(outcome.x, outcome.y);
  t += outcome.passed ? ", within" : ", " + std::to_string(outcome.difference) + " LSB over";
  return t + " a tolerance of " + std::to_string(p.tolerance) + "; why: " + p.why;
}

bool RunReport::any_run_failure() const {
  if (!unwritten.empty()) return true;
  for (const ComparisonRecord& r : records)
    if (fails_run(r.status)) return true;
  return false;
}

}  // namespace glc
