#include "harness/bench/sweep_findings.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>

namespace glc {
namespace {

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

// Backends that share one pipeline, with the method standing for each shading.
struct Family {
  std::string_view name;
  std::string_view flat, gouraud, phong;  // backends; empty: the family has no such shading
};

constexpr Family kFamilies[] = {
    {"reference (double)", "reference", "reference", "reference-phong"},
    {"reference (float)", "reference-float", "reference-float", "reference-phong-float"},
    {"Mesa llvmpipe (osmesa, glsl-phong)", "osmesa", "osmesa", "glsl-phong"},
    {"Mesa softpipe", "osmesa-softpipe", "osmesa-softpipe", ""},
};

constexpr std::string_view kShadings[] = {"flat", "gouraud", "phong"};

std::string_view backend_for(const Family& f, std::string_view shading) {
  return shading == "flat" ? f.flat : shading == "gouraud" ? f.gouraud : f.phong;
}

std::string capitalised(std::string_view shading) {
  std::string s(shading);
  if (!s.empty()) s[0] = static_cast<char>(s[0] - 'a' + 'A');
  return s;
}

using Series = std::vector<const SweepPoint*>;  // one method's measured points, by slices

struct Group {
  std::string scene;
  int size = 0;
  std::map<std::string, Series> series;  // by method label
};

std::vector<Group> groups_of(const std::vector<SweepPoint>& points) {
  std::vector<Group> groups;
  for (const SweepPoint& p : points) {
    if (p.failure) continue;
    auto it = std::find_if(groups.begin(), groups.end(),
                           [&](const Group& g) { return g.scene == p.scene && g.size == p.size; });
    if (it == groups.end()) it = groups.insert(groups.end(), Group{p.scene, p.size, {}});
    it->series[p.method.label()].push_back(&p);
  }
  for (Group& g : groups)
    for (auto& [label, s] : g.series)
      std::sort(s.begin(), s.end(),
                [](const SweepPoint* a, const SweepPoint* b) { return a->slices < b->slices; });
  return groups;
}

const Series* series_of(const Group& g, const Family& f, std::string_view shading) {
  const std::string_view backend = backend_for(f, shading);
  if (backend.empty()) return nullptr;
  const auto it = g.series.find(std::string(backend) + " " + std::string(shading));
  return it == g.series.end() || it->second.empty() ? nullptr : &it->second;
}

double ms(const SweepPoint* p) {
  return p->seconds() * 1000;
}

// For each tessellation of the better method in turn, the first tessellation of the cheaper one
// that reaches its RMSE; stops at the first it does not reach within the sweep.
void compare_pair(std::ostringstream& s, const std::string& where, std::string_view cheap,
                  const Series& a, std::string_view better, const Series& b) {
  for (const SweepPoint* target : b) {
    const double e = target->error.rmse_lsb;
    const auto reached = std::find_if(a.begin(), a.end(),
                                      [&](const SweepPoint* p) { return p->error.rmse_lsb <= e; });
    if (reached == a.end()) {
      const SweepPoint* last = a.back();
      s << where << capitalised(cheap) << " does not reach the RMSE " << capitalised(better)
        << " has at " << target->slices << " (" << fixed(e, 2) << " LSB) within " << last->slices
        << " slices: " << fixed(last->error.rmse_lsb, 2) << " LSB there, at "
        << fixed(ms(last) / ms(target), 1) << "x the time\n";
      return;
    }
    s << where << capitalised(cheap) << " needs " << (*reached)->slices
      << " slices to reach the RMSE " << capitalised(better) << " has at " << target->slices << " ("
      << fixed(e, 2) << " LSB), at " << fixed(ms(*reached) / ms(target), 1) << "x the time\n";
  }
}

// The first tessellation after which the next one buys less than 10% of the error.
void stops_paying(std::ostringstream& s, const std::string& where, std::string_view shading,
                  const Series& series) {
  for (std::size_t i = 0; i + 1 < series.size(); ++i) {
    const SweepPoint* p = series[i];
    const SweepPoint* q = series[i + 1];
    const double gain = 1 - q->error.rmse_lsb / std::max(p->error.rmse_lsb, 1e-12);
    if (gain < 0.1) {
      s << where << capitalised(shading) << " stops paying at " << p->slices
        << " slices: " << q->slices << " take " << fixed(ms(q) / ms(p), 1) << "x the time for "
        << fixed(100 * gain, 0) << "% less RMSE (" << fixed(p->error.rmse_lsb, 2) << " -> "
        << fixed(q->error.rmse_lsb, 2) << " LSB)\n";
      return;
    }
  }
}

}  // namespace

std::vector<std::size_t> pareto_front(const std::vector<const SweepPoint*>& points) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i]->failure) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (points[a]->seconds() != points[b]->seconds())
      return points[a]->seconds() < points[b]->seconds();
    return points[a]->error.rmse_lsb < points[b]->error.rmse_lsb;
  });
  std::vector<std::size_t> front;
  double best = 0;
  for (std::size_t i : order) {
    // Less error by 0.005 LSB at least, the tables' precision: a point no more accurate than a
    // faster one to two decimals does not extend the front.
    if (front.empty() || points[i]->error.rmse_lsb < best - 0.005) {
      front.push_back(i);
      best = points[i]->error.rmse_lsb;
    }
  }
  return front;
}

std::string sweep_findings(const std::vector<SweepPoint>& points) {
  std::ostringstream s;
  for (const Group& g : groups_of(points)) {
    for (const Family& f : kFamilies) {
      const std::string where =
          g.scene + " " + std::to_string(g.size) + "px, " + std::string(f.name) + ": ";
      const Series* flat = series_of(g, f, "flat");
      const Series* gouraud = series_of(g, f, "gouraud");
      const Series* phong = series_of(g, f, "phong");
      if (gouraud && phong) compare_pair(s, where, "gouraud", *gouraud, "phong", *phong);
      if (flat && gouraud) compare_pair(s, where, "flat", *flat, "gouraud", *gouraud);
      for (std::string_view shading : kShadings)
        if (const Series* series = series_of(g, f, shading))
          stops_paying(s, where, shading, *series);
    }
  }
  return s.str();
}

std::string sweep_trade_tables(const std::vector<SweepPoint>& points) {
  std::ostringstream s;
  for (const Group& g : groups_of(points)) {
    for (const Family& f : kFamilies) {
      std::vector<std::pair<std::string_view, const Series*>> present;
      for (std::string_view shading : kShadings)
        if (const Series* series = series_of(g, f, shading)) present.emplace_back(shading, series);
      if (present.size() < 2) continue;
      s << "\n#### " << g.scene << ", " << g.size << " x " << g.size << ", " << f.name << "\n\n";
      // Equal error: the best RMSE every shading reaches somewhere in the sweep.
      double target = 0;
      for (const auto& [shading, series] : present) {
        double best = series->front()->error.rmse_lsb;
        for (const SweepPoint* p : *series) best = std::min(best, p->error.rmse_lsb);
        target = std::max(target, best);
      }
      s << "Equal error (RMSE <= " << fixed(target, 2) << " LSB): the fastest point of each "
        << "shading that reaches it.\n\n| shading | time (ms) | slices | RMSE (LSB) |\n"
        << "|---|---|---|---|\n";
      for (const auto& [shading, series] : present) {
        const SweepPoint* fastest = nullptr;
        for (const SweepPoint* p : *series)
          if (p->error.rmse_lsb <= target && (!fastest || ms(p) < ms(fastest))) fastest = p;
        s << "| " << shading << " | " << fixed(ms(fastest), 2) << " | " << fastest->slices << " | "
          << fixed(fastest->error.rmse_lsb, 2) << " |\n";
      }
      // Equal time: the budgets are the times of the most accurate shading present.
      const Series& budgets = *present.back().second;
      s << "\nEqual time: the lowest RMSE (LSB, at slices) each shading reaches within the time "
        << present.back().first << " takes at each tessellation.\n\n| budget (ms) |";
      for (const auto& [shading, series] : present) s << ' ' << shading << " |";
      s << "\n|---|";
      for (std::size_t i = 0; i < present.size(); ++i) s << "---|";
      s << '\n';
      for (const SweepPoint* b : budgets) {
        s << "| " << fixed(ms(b), 2) << " (" << present.back().first << " " << b->slices << ") |";
        for (const auto& [shading, series] : present) {
          const SweepPoint* best = nullptr;
          for (const SweepPoint* p : *series)
            if (ms(p) <= ms(b) && (!best || p->error.rmse_lsb < best->error.rmse_lsb)) best = p;
          if (best)
            s << ' ' << fixed(best->error.rmse_lsb, 2) << " @ " << best->slices << " |";
          else
            s << " slower at every tessellation |";
        }
        s << '\n';
      }
    }
  }
  return s.str();
}

}  // namespace glc
