#include "harness/bench/bench_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "harness/backends/catalog.h"
#include "harness/isolation/render_info.h"
#include "harness/text/escape.h"

namespace glc {
namespace {

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

// PSNR is infinite for identical images (compare.h); "inf" is what spreadsheets read back.
std::string psnr_text(double psnr) {
  return std::isinf(psnr) ? "inf" : fixed(psnr, 2);
}

// RFC 4180: a field holding a comma, quote or line break is quoted, quotes doubled.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

struct Point {
  const BenchCase* c;
  const BenchRow* row;
};

std::vector<Point> measured_points(const std::vector<BenchCase>& cases) {
  std::vector<Point> points;
  for (const BenchCase& c : cases)
    for (const BenchRow& r : c.rows)
      if (r.timing) points.push_back({&c, &r});
  return points;
}

// Marker colours by backend, in known_backend_names() order; others grey.
std::string colour_of(const std::string& backend) {
  static const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                   "#8c564b", "#e377c2", "#17becf", "#bcbd22"};
  const auto& names = known_backend_names();
  const auto it = std::find(names.begin(), names.end(), backend);
  return it == names.end() || it - names.begin() >= 9 ? "#7f7f7f" : kColours[it - names.begin()];
}

// The plot's frame: x = log10(median ms) over whole decades, y = LSB from 0.
struct Axes {
  static constexpr double left = 70, top = 30, width = 620, height = 400;
  double decade_min = 0, decade_max = 1;
  double y_max = 1;

  double x(double ms) const {
    return left + (std::log10(ms) - decade_min) / (decade_max - decade_min) * width;
  }
  // 5% of the height stays free below 0 LSB, so markers at 0 are not drawn on the frame.
  double y(double lsb) const { return top + height * (0.95 - 0.9 * lsb / y_max); }
};

Axes axes_for(const std::vector<Point>& points) {
  Axes a;
  double lo = 1e300, hi = -1e300;
  int worst = 0;
  for (const Point& p : points) {
    const double ms = std::max(p.row->timing->median * 1000, 1e-6);
    lo = std::min(lo, std::log10(ms));
    hi = std::max(hi, std::log10(ms));
    worst = std::max(worst, p.row->accuracy.max_difference);
  }
  if (!points.empty()) {
    a.decade_min = std::floor(lo);
    a.decade_max = std::max(std::ceil(hi), a.decade_min + 1);
  }
  a.y_max = std::max(1, worst) * 1.1;
  return a;
}

void svg_axes(std::ostringstream& s, const Axes& a) {
  s << "<rect x=\"" << a.left << "\" y=\"" << a.top << "\" width=\"" << a.width << "\" height=\""
    << a.height << "\" fill=\"none\" stroke=\"#444\"/>\n";
  // Grid lines at 1, 2 and 5 times each power of ten, as on log paper.
  for (double d = a.decade_min; d <= a.decade_max; ++d)
    for (const double m : {1.0, 2.0, 5.0}) {
      const double ms = m * std::pow(10.0, d);
      if (std::log10(ms) > a.decade_max + 1e-9) break;
      const double x = a.x(ms);
      s << "<line x1=\"" << x << "\" y1=\"" << a.top << "\" x2=\"" << x << "\" y2=\""
        << a.top + a.height << "\" stroke=\"" << (m == 1 ? "#ccc" : "#eee") << "\"/>\n<text x=\""
        << x << "\" y=\"" << a.top + a.height + 16 << "\" text-anchor=\"middle\">" << ms
        << "</text>\n";
    }
  const int step = std::max(1, static_cast<int>(std::ceil(a.y_max / 8)));
  for (int lsb = 0; lsb <= a.y_max; lsb += step)
    s << "<text x=\"" << a.left - 6 << "\" y=\"" << a.y(lsb) + 4 << "\" text-anchor=\"end\">" << lsb
      << "</text>\n";
  s << "<text x=\"" << a.left + a.width / 2 << "\" y=\"" << a.top + a.height + 36
    << "\" text-anchor=\"middle\">median render time, ms (log scale)</text>\n"
    << "<text transform=\"translate(18," << a.top + a.height / 2
    << ") rotate(-90)\" text-anchor=\"middle\">max difference from the double reference, "
       "LSB</text>\n";
}

void svg_marker(std::ostringstream& s, const Axes& a, const Point& p) {
  const BenchRow& r = *p.row;
  const double x = a.x(std::max(r.timing->median * 1000, 1e-6));
  const double y = a.y(r.accuracy.max_difference);
  // The colour names the backend (see the legend), the label the case; the tooltip both.
  const std::string& name = p.c->name;
  const std::string label = name.substr(name.find_last_of('/') + 1);
  s << "<g><title>" << xml_escape(r.backend + " @ " + name) << ": "
    << fixed(r.timing->median * 1000, 3) << " ms, " << r.accuracy.max_difference
    << " LSB</title><circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"4\" fill=\""
    << colour_of(r.backend) << "\"/><text x=\"" << x + 6 << "\" y=\"" << y - 4
    << "\" font-size=\"9\">" << xml_escape(label) << "</text></g>\n";
}

void svg_legend(std::ostringstream& s, const Axes& a, const std::vector<Point>& points) {
  std::vector<std::string> backends;
  for (const Point& p : points)
    if (std::find(backends.begin(), backends.end(), p.row->backend) == backends.end())
      backends.push_back(p.row->backend);
  double y = a.top + 10;
  for (const std::string& b : backends) {
    s << "<circle cx=\"" << a.left + a.width + 24 << "\" cy=\"" << y << "\" r=\"4\" fill=\""
      << colour_of(b) << "\"/><text x=\"" << a.left + a.width + 34 << "\" y=\"" << y + 4 << "\">"
      << xml_escape(b) << "</text>\n";
    y += 18;
  }
}

std::string ratio_text(const BenchCase& c, const BenchRow& r) {
  if (!c.reference || c.reference->median <= 0) return "-";
  return fixed(r.timing->median / c.reference->median, 3);
}

}  // namespace

std::string bench_csv(const std::vector<BenchCase>& cases) {
  std::ostringstream s;
  s << "case,backend,width,height,repeat,median_ms,min_ms,max_ms,max_diff_lsb,over_1lsb,psnr,"
       "renderer\n";
  for (const Point& p : measured_points(cases)) {
    const BenchCase& c = *p.c;
    const BenchRow& r = *p.row;
    s << csv_field(c.name) << ',' << csv_field(r.backend) << ',' << c.width << ',' << c.height
      << ',' << c.repeat << ',' << fixed(r.timing->median * 1000, 4) << ','
      << fixed(r.timing->min * 1000, 4) << ',' << fixed(r.timing->max * 1000, 4) << ','
      << r.accuracy.max_difference << ',' << r.accuracy.over_threshold << ','
      << psnr_text(r.accuracy.psnr) << ',' << csv_field(r.renderer) << '\n';
  }
  return s.str();
}

std::string bench_svg(const std::vector<BenchCase>& cases) {
  const std::vector<Point> points = measured_points(cases);
  const Axes a = axes_for(points);
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"960\" height=\"480\" "
       "font-family=\"sans-serif\" font-size=\"11\">\n"
    << "<text x=\"" << a.left
    << "\" y=\"18\" font-size=\"13\">glconform bench: speed vs "
       "accuracy</text>\n";
  svg_axes(s, a);
  for (const Point& p : points) svg_marker(s, a, p);
  svg_legend(s, a, points);
  s << "</svg>\n";
  return s.str();
}

std::string bench_table(const std::vector<BenchCase>& cases) {
  std::ostringstream s;
  char line[512];
  for (const BenchCase& c : cases) {
    if (&c != &cases.front()) s << "\n";
    s << c.name << " (" << c.width << "x" << c.height << ", median of " << c.repeat
      << "; time/ref: median over the double reference's median in this run)\n";
    std::snprintf(line, sizeof line, "  %-22s %10s %10s %10s %9s %8s %9s %8s  %s\n", "backend",
                  "median ms", "min ms", "max ms", "time/ref", "max LSB", ">1 LSB", "PSNR",
                  "compared with");
    s << line;
    for (const BenchRow& r : c.rows) {
      if (!r.timing) {
        std::snprintf(line, sizeof line, "  %-22s %s: %s\n", r.backend.c_str(),
                      failure_kind_name(r.failure->kind),
                      r.failure->message.substr(0, r.failure->message.find('\n')).c_str());
      } else {
        std::snprintf(line, sizeof line, "  %-22s %10.3f %10.3f %10.3f %9s %8d %9ld %8s  %s\n",
                      r.backend.c_str(), r.timing->median * 1000, r.timing->min * 1000,
                      r.timing->max * 1000, ratio_text(c, r).c_str(), r.accuracy.max_difference,
                      r.accuracy.over_threshold, psnr_text(r.accuracy.psnr).c_str(),
                      r.accuracy_reference.label().c_str());
      }
      s << line;
    }
  }
  return s.str();
}

}  // namespace glc
