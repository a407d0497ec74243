#include "harness/stability/stability_report.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "harness/isolation/render_info.h"

namespace glc {
namespace {

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string percent(long part, long whole) {
  return whole ? fixed(100.0 * static_cast<double>(part) / static_cast<double>(whole), 2) + "%"
               : "0%";
}

std::string rgb(const std::array<std::uint8_t, 4>& c) {
  return "(" + std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]) +
         ")";
}

std::string number(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.7g", v);
  return text;
}

std::string blame_text(const PrecisionDiff& p) {
  if (p.shading_worst.difference == 0) return "";
  if (p.blame.empty())
    return p.double_backend == "reference-phong" ? "per fragment: not attributed" : "";
  const TermBlame& b = p.blame.front();
  if (b.lsb == 0)
    return "not a lighting term: no factor at the nearest vertices moves the colour (which "
           "primitive won the depth test, or where an edge fell)";
  if (b.term.starts_with("vertex stage"))
    return b.term + ": " + fixed(b.lsb, 2) + " LSB alone (float's eye position off by " +
           number(b.float_value) + ", its normal by " + number(b.double_value) + ") at " + p.vertex;
  return b.term + ": " + fixed(b.lsb, 2) + " LSB alone (float " + number(b.float_value) +
         ", double " + number(b.double_value) + ") at " + p.vertex;
}

void precision_line(std::ostringstream& s, const char* what, const PrecisionDiff& p) {
  const CompareStats& st = p.stats;
  s << "- " << what << " (" << p.single_backend << " vs " << p.double_backend << "): max "
    << st.max_difference << " LSB; " << st.over_threshold << " of " << st.compared
    << " pixels differ (" << percent(st.over_threshold, st.compared) << "), " << p.over_1lsb
    << " by more than 1 LSB";
  if (st.max_difference > 0)
    s << "; worst pixel (" << st.worst.x << ", " << st.worst.y << "): float "
      << rgb(st.worst.actual) << ", double " << rgb(st.worst.expected);
  s << '\n';
  if (p.float_only_undefined > 0)
    s << "  - undefined in float only (float's arithmetic failed where the spec defines a "
         "value): "
      << p.float_only_undefined << " pixels, up to " << p.float_only_undefined_max << " LSB\n";
  if (p.coverage_only > 0)
    s << "  - covered by one precision only: " << p.coverage_only << " pixels\n";
  if (p.shading_worst.difference > 0)
    s << "  - largest difference where both cover: " << p.shading_worst.difference << " LSB at ("
      << p.shading_worst.x << ", " << p.shading_worst.y << "): float "
      << rgb(p.shading_worst.actual) << ", double " << rgb(p.shading_worst.expected) << '\n';
  if (!p.blame.empty()) {
    s << "  - term: " << blame_text(p) << '\n';
    for (std::size_t i = 1; i < std::min<std::size_t>(p.blame.size(), 3); ++i)
      if (p.blame[i].lsb > 0)
        s << "  - then " << p.blame[i].term << ": " << fixed(p.blame[i].lsb, 2) << " LSB\n";
  }
}

bool breaks_down(const PrecisionDiff& p) {
  return p.stats.max_difference > 1 || p.float_only_undefined_max > 1;
}

}  // namespace

std::string stability_report(const std::vector<StabilityCase>& cases) {
  std::ostringstream s;
  s << "## Where float breaks down\n\nCases where the float reference is more than 1 LSB from "
       "the double one, outside the undefined masks or where only float's is set. Columns: the "
       "largest difference outside the masks and the share of pixels over 1 LSB; pixels float "
       "alone marks undefined (and the largest difference there); pixels one precision alone "
       "covers; the largest difference where both cover, and the term to blame for it.\n\n"
       "| case | shading | max (LSB) | > 1 LSB | undefined in float only | coverage only | max "
       "where both cover | the term to blame |\n|---|---|---|---|---|---|---|---|\n";
  bool any = false;
  for (const StabilityCase& c : cases) {
    for (const PrecisionDiff* p : {&c.fixed_function, &c.phong}) {
      if (!breaks_down(*p)) continue;
      any = true;
      s << "| " << c.name << " | " << (p == &c.phong ? "per fragment" : "per vertex") << " | "
        << p->stats.max_difference << " | " << percent(p->over_1lsb, p->stats.compared) << " | "
        << p->float_only_undefined << " px (" << p->float_only_undefined_max << " LSB) | "
        << p->coverage_only << " px | " << p->shading_worst.difference << " | " << blame_text(*p)
        << " |\n";
    }
  }
  if (!any) s << "| (none) | | | | | | | |\n";
  s << "\n## Every case\n";
  for (const StabilityCase& c : cases) {
    s << "\n### " << c.name << "\n\n"
      << c.description << " (" << c.width << " x " << c.height << ")\n\n";
    precision_line(s, "float vs double, per vertex", c.fixed_function);
    precision_line(s, "float vs double, Phong", c.phong);
    s << "- NaN or infinity in the pipeline: ";
    if (c.nonfinite.empty()) s << "none";
    for (std::size_t i = 0; i < c.nonfinite.size(); ++i) {
      const NonFinite& n = c.nonfinite[i];
      s << (i ? "; " : "") << n.term << " in " << n.precision << " at " << n.vertices
        << " vertices (first " << n.first << ")";
    }
    s << "; in the output: " << (c.output_finite ? "none" : "YES")
      << "; undefined pixels (spec): " << c.undefined_pixels << '\n';
    if (!c.backends.empty()) {
      s << "\n| Mesa backend | vs | max (LSB) | pixels > 1 LSB | worst pixel: Mesa, reference |\n"
           "|---|---|---|---|---|\n";
      for (const BackendDiff& b : c.backends) {
        s << "| " << b.backend << " | " << b.versus << " | ";
        if (b.failure) {
          s << failure_kind_name(b.failure->kind) << " | | |\n";
          continue;
        }
        s << b.stats.max_difference << " | " << percent(b.stats.over_threshold, b.stats.compared)
          << " | ";
        if (b.stats.max_difference > 0)
          s << "(" << b.stats.worst.x << ", " << b.stats.worst.y
            << "): " << rgb(b.stats.worst.actual) << ", " << rgb(b.stats.worst.expected);
        s << " |\n";
      }
    }
  }
  return s.str();
}

std::vector<std::string> stability_violations(const StabilityCase& c) {
  std::vector<std::string> out;
  const std::string at = c.name + ": ";
  if (!c.output_finite)
    out.push_back(at +
                  "a NaN, an infinity or a value outside [0, 1] reached "
                  "a reference's colour buffer");
  for (const PrecisionDiff* p : {&c.fixed_function, &c.phong}) {
    const CompareStats& st = p->stats;
    const std::string what = at + p->single_backend + " vs " + p->double_backend + ": ";
    if (st.worst.difference != st.max_difference)
      out.push_back(what + "the worst pixel's difference is not the max");
    if (st.over_threshold > st.compared || p->over_1lsb > st.over_threshold)
      out.push_back(what + "more pixels over a threshold than compared");
    if ((st.max_difference > 0) != (st.over_threshold > 0))
      out.push_back(what + "a max difference without a differing pixel, or the reverse");
    if ((st.max_difference > 1) != (p->over_1lsb > 0))
      out.push_back(what + "a max over 1 LSB without a pixel over 1 LSB, or the reverse");
  }
  // A factor that is not finite makes the colour it feeds NaN; the reference's colour is finite
  // (checked above), so it must have left that factor out or flagged the result undefined.
  bool nonfinite_double = false;
  for (const NonFinite& n : c.nonfinite) nonfinite_double |= n.precision == "double";
  if (nonfinite_double && c.undefined_pixels == 0 && c.fixed_function.stats.undefined == 0)
    out.push_back(at + "a NaN or infinity in a double factor, and no pixel is marked undefined");
  return out;
}

}  // namespace glc
