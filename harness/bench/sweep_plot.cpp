#include "harness/bench/sweep_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "harness/bench/sweep_findings.h"
#include "harness/text/escape.h"

namespace glc {
namespace {

constexpr double kPanelWidth = 560, kPanelHeight = 440, kLeft = 64, kTop = 48, kGap = 40;
constexpr double kCharWidth = 6.2, kLabelHeight = 12;  // 11px sans-serif, measured generously

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string colour_of(std::string_view shading) {
  return shading == "flat" ? "#d62728" : shading == "gouraud" ? "#1f77b4" : "#2ca02c";
}

enum class Marker { filled_circle, hollow_circle, square, triangle, diamond };

Marker marker_of(std::string_view backend) {
  if (backend == "reference" || backend == "reference-phong") return Marker::filled_circle;
  if (backend.starts_with("reference")) return Marker::hollow_circle;
  if (backend == "osmesa") return Marker::square;
  if (backend == "osmesa-softpipe") return Marker::triangle;
  return Marker::diamond;
}

void draw_marker(std::ostringstream& s, Marker m, double x, double y, const std::string& c) {
  switch (m) {
    case Marker::filled_circle:
      s << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"4\" fill=\"" << c << "\"/>\n";
      return;
    case Marker::hollow_circle:
      s << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"4\" fill=\"white\" stroke=\"" << c
        << "\" stroke-width=\"1.5\"/>\n";
      return;
    case Marker::square:
      s << "<rect x=\"" << x - 3.5 << "\" y=\"" << y - 3.5 << "\" width=\"7\" height=\"7\" fill=\""
        << c << "\"/>\n";
      return;
    case Marker::triangle:
      s << "<path d=\"M" << x << ' ' << y - 4.5 << " L" << x + 4.5 << ' ' << y + 3.5 << " L"
        << x - 4.5 << ' ' << y + 3.5 << " Z\" fill=\"" << c << "\"/>\n";
      return;
    case Marker::diamond:
      s << "<path d=\"M" << x << ' ' << y - 5 << " L" << x + 5 << ' ' << y << " L" << x << ' '
        << y + 5 << " L" << x - 5 << ' ' << y << " Z\" fill=\"" << c << "\"/>\n";
      return;
  }
}

struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

// Log axes over whole decades (x) and whole half-decades (y) around the data.
struct Axes {
  double left = 0, top = kTop;
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;  // log10
  double x(double ms) const {
    return left + kPanelWidth * (std::log10(ms) - x_min) / (x_max - x_min);
  }
  double y(double lsb) const {
    return top + kPanelHeight * (1 - (std::log10(std::max(lsb, 1e-3)) - y_min) / (y_max - y_min));
  }
};

void draw_axes(std::ostringstream& s, const Axes& a, const std::string& title) {
  s << "<text x=\"" << a.left << "\" y=\"" << a.top - 10 << "\" font-weight=\"bold\">"
    << xml_escape(title) << "</text>\n<rect x=\"" << a.left << "\" y=\"" << a.top << "\" width=\""
    << kPanelWidth << "\" height=\"" << kPanelHeight << "\" fill=\"none\" stroke=\"#888\"/>\n";
  for (int d = static_cast<int>(a.x_min); d <= static_cast<int>(a.x_max); ++d) {
    const double x = a.x(std::pow(10.0, d));
    s << "<line x1=\"" << x << "\" y1=\"" << a.top << "\" x2=\"" << x << "\" y2=\""
      << a.top + kPanelHeight << "\" stroke=\"#ddd\"/><text x=\"" << x << "\" y=\""
      << a.top + kPanelHeight + 16 << "\" text-anchor=\"middle\">"
      << fixed(std::pow(10.0, d), d < 0 ? -d : 0) << "</text>\n";
  }
  for (int d = static_cast<int>(std::floor(a.y_min)); d <= static_cast<int>(a.y_max); ++d) {
    const double y = a.y(std::pow(10.0, d));
    if (y < a.top - 0.5 || y > a.top + kPanelHeight + 0.5) continue;
    s << "<line x1=\"" << a.left << "\" y1=\"" << y << "\" x2=\"" << a.left + kPanelWidth
      << "\" y2=\"" << y << "\" stroke=\"#ddd\"/><text x=\"" << a.left - 6 << "\" y=\"" << y + 4
      << "\" text-anchor=\"end\">" << fixed(std::pow(10.0, d), d < 0 ? -d : 0) << "</text>\n";
  }
  s << "<text x=\"" << a.left + kPanelWidth / 2 << "\" y=\"" << a.top + kPanelHeight + 34
    << "\" text-anchor=\"middle\">median time per render (ms, log): CPU for the reference, wall "
       "for Mesa</text>\n"
    << "<text transform=\"translate(" << a.left - 44 << ',' << a.top + kPanelHeight / 2
    << ") rotate(-90)\" text-anchor=\"middle\">RMSE vs ground truth (LSB, log)</text>\n";
}

std::string short_label(const SweepPoint& p) {
  return std::string(p.method.backend) + " " + std::string(p.method.shading) + " " +
         std::to_string(p.slices);
}

// Places each label at the first candidate offset where it stays inside the panel and clear of
// every marker and every label placed before; a label that fits nowhere near its point goes
// further out with a leader line.
void draw_labels(std::ostringstream& s, const Axes& a, const std::vector<const SweepPoint*>& all,
                 const std::vector<const SweepPoint*>& front) {
  std::vector<Box> taken;
  for (const SweepPoint* p : all) {
    const double x = a.x(p->seconds() * 1000), y = a.y(p->error.rmse_lsb);
    taken.push_back({x - 5, y - 5, x + 5, y + 5});
  }
  const Box panel{a.left, a.top, a.left + kPanelWidth, a.top + kPanelHeight};
  for (const SweepPoint* p : front) {
    const std::string text = short_label(*p);
    const double w = kCharWidth * static_cast<double>(text.size());
    const double px = a.x(p->seconds() * 1000), py = a.y(p->error.rmse_lsb);
    bool placed = false;
    for (double r : {8.0, 20.0, 36.0, 56.0, 80.0}) {
      const std::pair<double, double> offsets[] = {{r, -r / 2},      {r, r / 2 + kLabelHeight},
                                                   {-r - w, -r / 2}, {-r - w, r / 2 + kLabelHeight},
                                                   {-w / 2, -r},     {-w / 2, r + kLabelHeight},
                                                   {r, 4},           {-r - w, 4}};
      for (const auto& [dx, dy] : offsets) {
        const Box b{px + dx, py + dy - kLabelHeight + 2, px + dx + w, py + dy + 3};
        if (b.x0 < panel.x0 || b.x1 > panel.x1 || b.y0 < panel.y0 || b.y1 > panel.y1) continue;
        if (std::any_of(taken.begin(), taken.end(), [&](const Box& t) { return t.overlaps(b); }))
          continue;
        taken.push_back(b);
        if (r > 8)
          s << "<line x1=\"" << px << "\" y1=\"" << py << "\" x2=\"" << (dx < 0 ? b.x1 : b.x0)
            << "\" y2=\"" << py + dy - 4 << "\" stroke=\"#999\" stroke-width=\"0.7\"/>\n";
        s << "<text x=\"" << b.x0 << "\" y=\"" << py + dy << "\">" << xml_escape(text)
          << "</text>\n";
        placed = true;
        break;
      }
      if (placed) break;
    }
  }
}

void draw_legend(std::ostringstream& s, double top) {
  double x = kLeft;
  for (std::string_view shading : {"flat", "gouraud", "phong"}) {
    s << "<rect x=\"" << x << "\" y=\"" << top - 9 << "\" width=\"10\" height=\"10\" fill=\""
      << colour_of(shading) << "\"/><text x=\"" << x + 14 << "\" y=\"" << top << "\">" << shading
      << "</text>\n";
    x += 90;
  }
  const std::pair<std::string_view, Marker> markers[] = {
      {"reference (double)", Marker::filled_circle},
      {"reference (float)", Marker::hollow_circle},
      {"osmesa (llvmpipe)", Marker::square},
      {"osmesa-softpipe", Marker::triangle},
      {"glsl-gouraud, glsl-phong", Marker::diamond}};
  for (const auto& [name, m] : markers) {
    draw_marker(s, m, x + 5, top - 4, "#444");
    s << "<text x=\"" << x + 14 << "\" y=\"" << top << "\">" << name << "</text>\n";
    x += 14 + kCharWidth * static_cast<double>(name.size()) + 24;
  }
  s << "<text x=\"" << kLeft << "\" y=\"" << top + 20
    << "\">line: the Pareto front (no point is both faster and more accurate); labels: backend, "
       "shading, slices, on the front only</text>\n";
}

}  // namespace

std::string sweep_svg(const std::vector<SweepPoint>& points) {
  int size = 0;
  std::vector<std::string> scenes;
  for (const SweepPoint& p : points) {
    size = std::max(size, p.size);
    if (std::find(scenes.begin(), scenes.end(), p.scene) == scenes.end()) scenes.push_back(p.scene);
  }
  const double width = kLeft + static_cast<double>(scenes.size()) * (kPanelWidth + kGap + kLeft);
  const double height = kTop + kPanelHeight + 100;
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" "
       "fill=\"white\"/>\n";
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    std::vector<const SweepPoint*> panel;
    for (const SweepPoint& p : points)
      if (p.scene == scenes[k] && p.size == size && !p.failure) panel.push_back(&p);
    if (panel.empty()) continue;
    Axes a;
    a.left = kLeft + static_cast<double>(k) * (kPanelWidth + kGap + kLeft);
    double t0 = 1e300, t1 = 0, e0 = 1e300, e1 = 0;
    for (const SweepPoint* p : panel) {
      t0 = std::min(t0, p->seconds() * 1000);
      t1 = std::max(t1, p->seconds() * 1000);
      e0 = std::min(e0, std::max(p->error.rmse_lsb, 1e-3));
      e1 = std::max(e1, std::max(p->error.rmse_lsb, 1e-3));
    }
    a.x_min = std::floor(std::log10(t0));
    a.x_max = std::max(a.x_min + 1, std::ceil(std::log10(t1)));
    a.y_min = std::floor(2 * std::log10(e0)) / 2 - 0.25;
    a.y_max = std::ceil(2 * std::log10(e1)) / 2 + 0.25;
    draw_axes(s, a, scenes[k] + ", " + std::to_string(size) + " x " + std::to_string(size));
    const std::vector<std::size_t> front_index = pareto_front(panel);
    std::vector<const SweepPoint*> front;
    s << "<polyline fill=\"none\" stroke=\"#555\" stroke-width=\"1.2\" points=\"";
    for (std::size_t i : front_index) {
      front.push_back(panel[i]);
      s << a.x(panel[i]->seconds() * 1000) << ',' << a.y(panel[i]->error.rmse_lsb) << ' ';
    }
    s << "\"/>\n";
    for (const SweepPoint* p : panel)
      draw_marker(s, marker_of(p->method.backend), a.x(p->seconds() * 1000), a.y(p->error.rmse_lsb),
                  colour_of(p->method.shading));
    draw_labels(s, a, panel, front);
  }
  draw_legend(s, kTop + kPanelHeight + 62);
  s << "</svg>\n";
  return s.str();
}

}  // namespace glc
