#include "harness/bench/sweep_report.h"

#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "harness/isolation/render_info.h"

namespace glc {
namespace {

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

// RFC 4180: a field holding a comma, quote or line break is quoted, quotes doubled.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string rgb_text(const int (&c)[3]) {
  return std::to_string(c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(c[2]);
}

std::string rgb_text(const double (&c)[3]) {
  return fixed(c[0], 1) + " " + fixed(c[1], 1) + " " + fixed(c[2], 1);
}

}  // namespace

std::string sweep_csv(const std::vector<SweepPoint>& points) {
  std::ostringstream s;
  s << "scene,slices,size,backend,shading,precision,triangles,threads,repeat,status,"
       "wall_median_ms,wall_min_ms,wall_max_ms,cpu_ms,rmse_lsb,max_lsb,share_over_2lsb,worst_x,"
       "worst_y,worst_actual,worst_truth,compared_pixels,silhouette_pixels,renderer\n";
  for (const SweepPoint& p : points) {
    s << p.scene << ',' << p.slices << ',' << p.size << ',' << p.method.backend << ','
      << p.method.shading << ',' << p.method.precision << ',' << p.triangles << ',' << p.threads
      << ',' << p.repeat << ',';
    if (p.failure) {
      s << failure_kind_name(p.failure->kind) << ",,,,,,,,,,,,,,\n";
      continue;
    }
    const TruthError& e = p.error;
    s << "ok," << fixed(p.wall->median * 1000, 4) << ',' << fixed(p.wall->min * 1000, 4) << ','
      << fixed(p.wall->max * 1000, 4) << ',' << (p.cpu ? fixed(*p.cpu * 1000, 4) : "") << ','
      << fixed(e.rmse_lsb, 4) << ',' << fixed(e.max_lsb, 2) << ',' << fixed(e.share_over_2lsb, 5)
      << ',' << e.worst_x << ',' << e.worst_y << ',' << rgb_text(e.worst_actual) << ','
      << rgb_text(e.worst_truth) << ',' << e.compared << ',' << e.silhouette_only << ','
      << csv_field(p.renderer) << '\n';
  }
  return s.str();
}

std::string sweep_markdown(const std::vector<SweepPoint>& points) {
  // scene, size -> method label -> slices -> point
  std::map<std::pair<std::string, int>, std::map<std::string, std::map<int, const SweepPoint*>>>
      tables;
  std::map<std::pair<std::string, int>, std::vector<std::string>> method_order;
  std::set<int> all_slices;
  for (const SweepPoint& p : points) {
    const auto key = std::pair{p.scene, p.size};
    const std::string label = p.method.label();
    auto& methods = tables[key];
    if (!methods.count(label)) method_order[key].push_back(label);
    methods[label][p.slices] = &p;
    all_slices.insert(p.slices);
  }
  std::ostringstream s;
  s << "Each cell: RMSE against the ground truth in LSB / median time per render in ms: CPU for "
       "the "
       "reference (one thread, this process), wall for Mesa (max LSB in "
       "brackets). Pixels only one of the ideal and the tessellated silhouettes covers are left "
       "out (sweep.csv: silhouette_pixels).\n";
  for (const auto& [key, methods] : tables) {
    s << "\n### " << key.first << ", " << key.second << " x " << key.second << "\n\n| method |";
    for (int n : all_slices) s << ' ' << n << " slices |";
    s << "\n|---|";
    for (std::size_t i = 0; i < all_slices.size(); ++i) s << "---|";
    s << '\n';
    for (const std::string& label : method_order.at(key)) {
      s << "| " << label << " |";
      const auto& by_slices = methods.at(label);
      for (int n : all_slices) {
        const auto it = by_slices.find(n);
        if (it == by_slices.end()) {
          s << " |";
        } else if (it->second->failure) {
          s << ' ' << failure_kind_name(it->second->failure->kind) << " |";
        } else {
          const SweepPoint& p = *it->second;
          s << ' ' << fixed(p.error.rmse_lsb, 2) << " / " << fixed(p.seconds() * 1000, 2) << " ("
            << fixed(p.error.max_lsb, 0) << ") |";
        }
      }
      s << '\n';
    }
  }
  return s.str();
}

}  // namespace glc
