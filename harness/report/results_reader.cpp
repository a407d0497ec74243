#include "harness/report/results_reader.h"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "harness/case/load_case.h"
#include "harness/report/json_fields.h"

namespace glc {
namespace {

constexpr int kIntMin = std::numeric_limits<int>::min();
constexpr int kIntMax = std::numeric_limits<int>::max();

Status status_of(const JsonFields& f, const YAML::Node& record) {
  const std::string name = f.text(record, "status");
  std::string known;
  for (const Status s : kAllStatuses) {
    if (name == status_name(s)) return s;
    known += std::string(known.empty() ? "" : ", ") + status_name(s);
  }
  f.fail(record["status"], "unknown status '" + name + "', expected one of " + known);
}

RenderInfo render_of(const JsonFields& f, const YAML::Node& object, const char* key) {
  const YAML::Node j = f.member(object, key, "an object");
  RenderInfo r;
  r.variant = f.text(j, "variant");
  r.renderer = f.text(j, "renderer");
  r.version = f.text(j, "version");
  r.seconds = f.number(j, "seconds");
  r.image = f.text_or_empty(j, "image");
  r.failure = f.text_or_empty(j, "failure");
  return r;
}

std::array<std::uint8_t, 4> rgba_of(const JsonFields& f, const YAML::Node& object,
                                    const char* key) {
  const std::vector<int> v = f.integers(f.member(object, key, "a list of 4 numbers"),
                                        std::string("\"") + key + "\"", 4, 4, 0, 255);
  return {static_cast<std::uint8_t>(v[0]), static_cast<std::uint8_t>(v[1]),
          static_cast<std::uint8_t>(v[2]), static_cast<std::uint8_t>(v[3])};
}

CompareStats stats_of(const JsonFields& f, const YAML::Node& j) {
  CompareStats s;
  s.max_difference = f.integer(j, "max_difference");
  const YAML::Node worst = f.member(j, "worst_pixel", "an object");
  s.worst.x = f.integer(worst, "x");
  s.worst.y = f.integer(worst, "y");
  s.worst.expected = rgba_of(f, worst, "expected");
  s.worst.actual = rgba_of(f, worst, "actual");
  s.worst.difference = s.max_difference;  // the worst pixel is the first with max_difference
  s.mean = f.number(j, "mean");
  s.rmse = f.number(j, "rmse");
  s.psnr = f.number_or_infinity(j, "psnr");
  s.compared = static_cast<long>(f.whole(j, "compared"));
  s.undefined = static_cast<long>(f.whole(j, "undefined"));
  s.over_threshold = static_cast<long>(f.whole(j, "over_threshold"));
  s.edge_excused = static_cast<long>(f.whole(j, "edge_excused"));
  s.failing = static_cast<long>(f.whole(j, "failing"));
  s.coverage_mismatch = static_cast<long>(f.whole(j, "coverage_mismatch"));
  return s;
}

// The colour a probe expects or observed: 3 numbers for an rgb probe, 4 with alpha.
std::array<int, 4> colour_of(const JsonFields& f, const YAML::Node& v, const char* key,
                             bool check_alpha) {
  const std::size_t n = check_alpha ? 4 : 3;
  const std::vector<int> c = f.integers(v, std::string("\"") + key + "\"", n, n, kIntMin, kIntMax);
  return {c[0], c[1], c[2], check_alpha ? c[3] : 0};
}

ProbeRecord probe_of(const JsonFields& f, const YAML::Node& j) {
  ProbeRecord p;
  p.variant = f.text(j, "variant");
  const std::vector<int> region = f.integers(f.member(j, "region", "a list of 4 numbers"),
                                             "\"region\"", 4, 4, kIntMin, kIntMax);
  p.probe.x0 = region[0];
  p.probe.y0 = region[1];
  p.probe.x1 = region[2];
  p.probe.y1 = region[3];
  const YAML::Node expected = f.member(j, "expected", "a list of 3 or 4 numbers");
  f.integers(expected, "\"expected\"", 3, 4, kIntMin, kIntMax);
  p.probe.check_alpha = expected.size() == 4;
  p.probe.rgba = colour_of(f, expected, "expected", p.probe.check_alpha);
  p.probe.tolerance = f.integer(j, "tolerance");
  p.probe.why = f.text(j, "why");
  p.probe.line = f.integer(j, "case_line");
  p.outcome.passed = f.boolean(j, "passed");
  const YAML::Node observed = f.member(j, "observed", "a list of numbers or null");
  p.outcome.outside = observed.IsNull();
  if (!p.outcome.outside) {
    p.outcome.observed = colour_of(f, observed, "observed", p.probe.check_alpha);
    const std::vector<int> at =
        f.integers(f.member(j, "at", "a list of 2 numbers"), "\"at\"", 2, 2, kIntMin, kIntMax);
    p.outcome.x = at[0];
    p.outcome.y = at[1];
    p.outcome.difference = f.integer(j, "difference");
  }
  return p;
}

BuiltinStateRecord builtin_state_of(const JsonFields& f, const YAML::Node& j) {
  BuiltinStateRecord b;
  b.members = f.integer(j, "members");
  b.draws = f.integer(j, "draws");
  b.checked = f.integer(j, "checked");
  b.matched = f.integer(j, "matched");
  b.undefined = f.integer(j, "not_derived");
  b.mismatches = f.texts(j, "mismatches");
  b.known = f.texts(j, "known");
  b.stale = f.texts(j, "stale");
  for (const YAML::Node& e : f.list(j, "per_member")) {
    BuiltinMemberRecord m;
    m.member = f.text(e, "member");
    m.checked = f.integer(e, "checked");
    m.undefined = f.integer(e, "not_derived");
    m.mismatches = f.integer(e, "mismatches");
    m.known = f.integer(e, "known");
    m.max_ulps = f.whole(e, "max_ulps");
    m.max_bound_used = f.number(e, "max_bound_used");
    b.per_member.push_back(std::move(m));
  }
  return b;
}

ComparisonRecord record_of(const JsonFields& f, const YAML::Node& j) {
  ComparisonRecord r;
  CaseInfo& c = r.case_info;
  c.name = f.text(j, "case");
  c.path = f.text(j, "case_file");
  c.description = f.text(j, "description");
  c.tags = f.texts(j, "tags");
  c.features = f.texts(j, "features");
  c.probes = f.integer(j, "case_probes");
  r.status = status_of(f, j);
  r.message = f.text(j, "message");
  r.tolerance.threshold = f.integer(j, "threshold");
  r.tolerance.edge = f.integer(j, "edge");
  r.expected = render_of(f, j, "expected");
  r.actual = render_of(f, j, "actual");
  const YAML::Node stats = f.member(j, "stats", "an object or null");
  r.compared = !stats.IsNull();
  if (r.compared) r.stats = stats_of(f, stats);
  r.compare_seconds = f.number(j, "compare_seconds");
  r.heatmap = f.text_or_empty(j, "heatmap");
  r.error_mask = f.text_or_empty(j, "error_mask");
  for (const YAML::Node& p : f.list(j, "probes")) r.probes.push_back(probe_of(f, p));
  const YAML::Node builtin = f.member(j, "builtin_state", "an object or null");
  if (!builtin.IsNull()) r.builtin_state = builtin_state_of(f, builtin);
  const YAML::Node deviation = f.member(j, "known_deviation", "an object or null");
  if (!deviation.IsNull()) {
    r.deviation_reason = f.text(deviation, "reason");
    r.deviation_evidence = f.text(deviation, "evidence");
  }
  return r;
}

ShardInfo shard_of(const JsonFields& f, const YAML::Node& object) {
  const YAML::Node j = f.member(object, "shard", "an object");
  ShardInfo s{f.integer(j, "index"), f.integer(j, "count")};
  if (s.count < 1 || s.index < 1 || s.index > s.count)
    f.fail(j, "the shard must be I of N with 1 <= I <= N, found " + std::to_string(s.index) +
                  " of " + std::to_string(s.count));
  return s;
}

}  // namespace

RunReport parse_results_json(const std::string& text, const std::string& path) {
  const JsonFields f(path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw CaseError(path, e.mark.line + 1, e.mark.column + 1, "not JSON: " + e.msg);
  }
  if (!root.IsMap()) f.fail(root, "expected the object glconform writes as results.json");
  if (f.text(root, "tool") != "glconform")
    f.fail(root["tool"], "\"tool\" must be \"glconform\": this results.json is not glconform's");
  RunReport report;
  report.out_dir = std::filesystem::path(path).parent_path().string();
  if (report.out_dir.empty()) report.out_dir = ".";
  report.complete = f.boolean(root, "complete");
  report.command = f.text(root, "command");
  if (root["headline"]) report.headline = f.text(root, "headline");
  report.started_utc = f.text(root, "started_utc");
  report.elapsed_seconds = f.number(root, "elapsed_seconds");
  report.cases_total = f.integer(root, "cases_total");
  report.cases_done = f.integer(root, "cases_done");
  if (root["shard"]) report.shard = shard_of(f, root);
  if (root["merged_shards"]) {
    for (const YAML::Node& m : f.list(root, "merged_shards")) {
      MergedShard s;
      s.dir = f.text(m, "dir");
      s.shard = shard_of(f, m);
      s.command = f.text(m, "command");
      s.started_utc = f.text(m, "started_utc");
      s.elapsed_seconds = f.number(m, "elapsed_seconds");
      s.cases = f.integer(m, "cases");
      report.merged_shards.push_back(std::move(s));
    }
  }
  if (root["selection"]) {
    const YAML::Node j = f.member(root, "selection", "an object");
    SelectionInfo s;
    s.paths = f.texts(j, "paths");
    s.cases_root = f.text(j, "cases_root");
    s.backends = f.texts(j, "backends");
    s.filter = f.text(j, "filter");
    report.selection = std::move(s);
  }
  for (const YAML::Node& r : f.list(root, "results")) report.records.push_back(record_of(f, r));
  return report;
}

RunReport read_results_json(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw CaseError(path, 1, 1,
                    std::filesystem::exists(path, ec)
                        ? "not a regular file; expected a results.json"
                        : "no such file; expected the results.json of a glconform run");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CaseError(path, 1, 1, std::string("cannot read: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_results_json(text.str(), path);
}

}  // namespace glc
