#include "harness/explore/explore_report.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "harness/compare/heatmap.h"
#include "harness/explore/scene_file.h"
#include "harness/image/atomic_file.h"
#include "harness/image/png_io.h"
#include "harness/report/stats_text.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

std::string slug(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
    if (ok)
      out += c;
    else if (!out.empty() && out.back() != '-')
      out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out;
}

std::string keys_text(const Signature& s) {
  std::string out;
  for (const std::string& k : s.keys) out += (out.empty() ? "" : ", ") + k;
  return out.empty() ? "(no state key)" : out;
}

std::string where_text(const Disagreement& d) {
  if (!d.has_pixel) return {};
  return "window pixel (" + std::to_string(d.worst.x) + ", " + std::to_string(d.worst.y) +
         ") (GL window coordinates, y up): expected " + rgba_text(d.worst.expected) + " (" +
         d.pair.expected.label() + "), actual " + rgba_text(d.worst.actual) + " (" +
         d.pair.actual.label() + "), " + std::to_string(d.failing) + " failing pixels";
}

std::string scenes_text(const Finding& f) {
  std::string out;
  for (const std::uint64_t i : f.scene_indices)
    out += (out.empty() ? "" : ", ") + std::to_string(i);
  return out;
}

}  // namespace

std::string finding_header(const Finding& f, const ExploreOptions& options) {
  const Disagreement& d = f.disagreement;
  std::string h = "Found by glconform explore --seed " + std::to_string(options.seed) + ": scene " +
                  std::to_string(f.scene_index) + " first, " + std::to_string(f.hits) +
                  " scene(s) in all (scenes " + scenes_text(f) + ").\n";
  h += "What differs: " + d.pair.label() + ", " + d.kind + ": " + d.summary + "\n";
  if (d.has_pixel) h += "Where: " + where_text(d) + "\n";
  h += "Needs: " + keys_text(f.signature) + "\n";
  if (!f.known.empty()) h += "Known deviation: " + f.known + "\n";
  if (!d.pair.builtin_state)
    h += "See it: glconform render THIS.yaml --backend " + d.pair.actual.backend + " -o out.png";
  return h;
}

namespace {

struct Family {
  Signature signature{};             // family_of() of its findings' signatures
  std::vector<std::string> pairs{};  // each finding's pair, in finding order
  long hits = 0;
  std::string known{};  // the first finding's recorded deviation, if any
  std::vector<std::string> files{};
};

// The findings grouped by family_of(): one bug seen through several submit paths once.
std::vector<Family> families(const std::vector<Finding>& findings) {
  std::vector<Family> out;
  std::map<Signature, std::size_t> at;
  for (const Finding& f : findings) {
    const Signature family = family_of(f.signature);
    auto [it, fresh] = at.emplace(family, out.size());
    if (fresh) out.push_back({family, {}, 0, f.known, {}});
    Family& g = out[it->second];
    g.pairs.push_back(f.signature.pair);
    g.hits += f.hits;
    if (g.known.empty()) g.known = f.known;
    if (!f.file.empty()) g.files.push_back(f.file);
  }
  return out;
}

std::string joined(const std::vector<std::string>& texts) {
  std::string out;
  for (const std::string& t : texts) out += (out.empty() ? "" : ", ") + t;
  return out;
}

std::string families_section(const std::vector<Finding>& findings) {
  const std::vector<Family> groups = families(findings);
  std::string md =
      "## Families\n\nThe findings below grouped by kind and needed keys across the "
      "submit paths of a backend: " +
      std::to_string(groups.size()) + " families of " + std::to_string(findings.size()) +
      " findings.\n\n| family | pairs | scenes | known deviation | first case |\n"
      "|---|---|---|---|---|\n";
  for (const Family& g : groups)
    md += "| " + g.signature.text() + " | " + joined(g.pairs) + " | " + std::to_string(g.hits) +
          " | " + (g.known.empty() ? "" : g.known.substr(0, g.known.find(':'))) + " | " +
          (g.files.empty() ? "" : "[" + g.files.front() + "](" + g.files.front() + ")") + " |\n";
  return md + "\n";
}

}  // namespace

std::size_t family_count(const std::vector<Finding>& findings) {
  return families(findings).size();
}

std::string write_explore_report(ExploreResult& result, const ExploreOptions& options) {
  const fs::path out(options.out_dir);
  fs::create_directories(out / "findings" / "known");
  std::string md = "# glconform explore\n\n";
  const ExploreStats& s = result.stats;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "Seed %llu, %.0f s on %d thread(s): %ld scenes (%.2f/s), %ld comparisons "
                "(%.1f/s) and %ld more while minimizing, %ld disagreeing verdicts (%ld of them "
                "explained by modelled Mesa deviations), %ld scenes the loader refused, %ld not "
                "judged (a non-convex polygon or a clipped smooth one, whose picture spec 2.6.1 "
                "and 3.5.1 leave open). Coverage of state "
                "values: %zu of %zu.\n\n",
                static_cast<unsigned long long>(options.seed), s.seconds, options.jobs, s.scenes,
                s.scenes / std::max(s.seconds, 1e-3), s.comparisons,
                s.comparisons / std::max(s.seconds, 1e-3), s.minimize_comparisons, s.hits,
                s.explained_hits, s.invalid_scenes, s.open_scenes, s.coverage_reached,
                s.coverage_total);
  md += buf;
  if (!s.first_invalid.empty()) md += "First refused scene: `" + s.first_invalid + "`\n\n";
  md +=
      "| # | pair | kind | needs | scenes | known deviation | case "
      "|\n|---|---|---|---|---|---|---|\n";
  int n = 0;
  for (Finding& f : result.findings) {
    ++n;
    char id[16];
    std::snprintf(id, sizeof id, "%02d", n);
    const std::string name = std::string(id) + "-" + slug(f.disagreement.pair.actual.label()) +
                             "-" + slug(f.disagreement.kind);
    const fs::path rel = fs::path("findings") / (f.known.empty() ? "" : "known") / (name + ".yaml");
    CaseNode doc = f.minimized;
    CaseNode described = CaseNode::mapping();
    described.set("description",
                  CaseNode::string(f.disagreement.pair.label() + " disagree (" +
                                   f.disagreement.kind + "); needs " + keys_text(f.signature)));
    for (auto& [k, v] : doc.entries)
      if (k != "description") described.set(k, v);
    write_file_atomically((out / rel).string(),
                          write_case_yaml(described, finding_header(f, options)));
    f.file = rel.generic_string();
    md += "| " + std::string(id) + " | " + f.disagreement.pair.label() + " | " +
          f.disagreement.kind + " | " + keys_text(f.signature) + " | " + std::to_string(f.hits) +
          " | " + (f.known.empty() ? "" : f.known.substr(0, f.known.find(':'))) + " | [" + f.file +
          "](" + f.file + ") |\n";
  }
  md += "\n" + families_section(result.findings);
  n = 0;
  for (const Finding& f : result.findings) {
    ++n;
    const Disagreement& d = f.disagreement;
    md += "## " + std::to_string(n) + ". " + d.pair.label() + ": " + d.kind + "\n\n";
    md += "- case: [" + f.file + "](" + f.file + ")\n";
    md += "- needs: " + keys_text(f.signature) + "\n";
    md += "- what: " + d.summary + "\n";
    if (d.has_pixel) md += "- where: " + where_text(d) + "\n";
    md += "- scenes: " + std::to_string(f.hits) + " (first " + scenes_text(f) + "; scene " +
          std::to_string(f.scene_index) + " has scene seed " + std::to_string(f.scene_seed) +
          "), minimized in " + std::to_string(f.minimize_tests) + " tests\n";
    if (!f.known.empty()) md += "- known deviation: " + f.known + "\n";
    if (d.expected_image && d.actual_image && d.comparison) {
      const fs::path dir = fs::path("images") / std::to_string(n);
      fs::create_directories(out / dir);
      write_png((out / dir / "expected.png").string(), *d.expected_image);
      write_png((out / dir / "actual.png").string(), *d.actual_image);
      write_png((out / dir / "heat.png").string(), heatmap(*d.expected_image, *d.comparison));
      md += "\n| expected (" + d.pair.expected.label() + ") | actual (" + d.pair.actual.label() +
            ") | difference |\n|---|---|---|\n| ![](" + (dir / "expected.png").generic_string() +
            ") | ![](" + (dir / "actual.png").generic_string() + ") | ![](" +
            (dir / "heat.png").generic_string() + ") |\n";
    }
    md += "\n";
  }
  if (!s.coverage_missing.empty()) {
    md += "## State values no scene reached\n\n";
    for (const std::string& item : s.coverage_missing) md += "- " + item + "\n";
  }
  const fs::path report = out / "report.md";
  write_file_atomically(report.string(), md);
  return report.string();
}

std::string explore_summary(const ExploreResult& result) {
  const ExploreStats& s = result.stats;
  long known = 0;
  for (const Finding& f : result.findings) known += f.known.empty() ? 0 : 1;
  char buf[512];
  std::snprintf(
      buf, sizeof buf,
      "%ld scenes, %ld comparisons in %.0f s (%.1f/s), %ld hits (%ld explained by modelled "
      "deviations), %zu findings in %zu families across submit paths (%ld new, %ld known "
      "deviations), %ld scenes refused, %ld not judged (left open by the spec), coverage "
      "%zu/%zu\n",
      s.scenes, s.comparisons, s.seconds, s.comparisons / std::max(s.seconds, 1e-3), s.hits,
      s.explained_hits, result.findings.size(), family_count(result.findings),
      static_cast<long>(result.findings.size()) - known, known, s.invalid_scenes, s.open_scenes,
      s.coverage_reached, s.coverage_total);
  std::string out = buf;
  for (const Finding& f : result.findings)
    out += "  " + std::string(f.known.empty() ? "new   " : "known ") + std::to_string(f.hits) +
           "x " + f.signature.text() + (f.file.empty() ? "" : "  -> " + f.file) + "\n";
  return out;
}

}  // namespace glc
