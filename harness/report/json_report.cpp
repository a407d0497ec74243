#include "harness/report/json_report.h"

#include <map>

#include "harness/report/coverage.h"
#include "harness/report/stats_text.h"
#include "harness/text/json.h"

namespace glc {
namespace {

Json text_or_null(const std::string& s) {
  return s.empty() ? Json::null() : Json::string(s);
}

Json string_array(const std::vector<std::string>& items) {
  Json list = Json::array();
  for (const std::string& s : items) list.push(Json::string(s));
  return list;
}

Json rgba_array(const std::array<std::uint8_t, 4>& c) {
  Json list = Json::array();
  for (const std::uint8_t v : c) list.push(Json::number(v));
  return list;
}

Json render_json(const RenderInfo& r) {
  Json j = Json::object();
  j.set("variant", Json::string(r.variant));
  j.set("renderer", Json::string(r.renderer));
  j.set("version", Json::string(r.version));
  j.set("seconds", Json::number(r.seconds));
  j.set("image", text_or_null(r.image));
  j.set("failure", text_or_null(r.failure));
  return j;
}

Json stats_json(const CompareStats& s) {
  Json worst = Json::object();
  worst.set("x", Json::number(s.worst.x));
  worst.set("y", Json::number(s.worst.y));
  worst.set("coordinates", Json::string("GL window, y up"));
  worst.set("expected", rgba_array(s.worst.expected));
  worst.set("actual", rgba_array(s.worst.actual));
  Json j = Json::object();
  j.set("max_difference", Json::number(s.max_difference));
  j.set("worst_pixel", std::move(worst));
  j.set("mean", Json::number(s.mean));
  j.set("rmse", Json::number(s.rmse));
  j.set("psnr", Json::number(s.psnr));
  j.set("compared", Json::number(static_cast<double>(s.compared)));
  j.set("undefined", Json::number(static_cast<double>(s.undefined)));
  j.set("over_threshold", Json::number(static_cast<double>(s.over_threshold)));
  j.set("edge_excused", Json::number(static_cast<double>(s.edge_excused)));
  j.set("failing", Json::number(static_cast<double>(s.failing)));
  j.set("coverage_mismatch", Json::number(static_cast<double>(s.coverage_mismatch)));
  j.set("failing_share", Json::number(s.failing_share()));
  return j;
}

Json probes_json(const std::vector<ProbeRecord>& probes) {
  Json list = Json::array();
  for (const ProbeRecord& p : probes) {
    const auto numbers = [](std::initializer_list<int> values) {
      Json a = Json::array();
      for (const int v : values) a.push(Json::number(v));
      return a;
    };
    const std::array<int, 4>& e = p.probe.rgba;
    const std::array<int, 4>& o = p.outcome.observed;
    Json j = Json::object();
    j.set("variant", Json::string(p.variant));
    j.set("region", numbers({p.probe.x0, p.probe.y0, p.probe.x1, p.probe.y1}));
    j.set("expected",
          p.probe.check_alpha ? numbers({e[0], e[1], e[2], e[3]}) : numbers({e[0], e[1], e[2]}));
    j.set("tolerance", Json::number(p.probe.tolerance));
    j.set("why", Json::string(p.probe.why));
    j.set("case_line", Json::number(p.probe.line));
    j.set("passed", Json::boolean(p.outcome.passed));
    if (p.outcome.outside) {
      j.set("observed", Json::null());
    } else {
      j.set("observed",
            p.probe.check_alpha ? numbers({o[0], o[1], o[2], o[3]}) : numbers({o[0], o[1], o[2]}));
      j.set("at", numbers({p.outcome.x, p.outcome.y}));
      j.set("difference", Json::number(p.outcome.difference));
    }
    list.push(std::move(j));
  }
  return list;
}

Json builtin_state_json(const std::optional<BuiltinStateRecord>& b) {
  if (!b) return Json::null();
  Json j = Json::object();
  j.set("members", Json::number(b->members));
  j.set("draws", Json::number(b->draws));
  j.set("checked", Json::number(b->checked));
  j.set("matched", Json::number(b->matched));
  j.set("not_derived", Json::number(b->undefined));
  j.set("mismatches", string_array(b->mismatches));
  j.set("known", string_array(b->known));
  j.set("stale", string_array(b->stale));
  Json per_member = Json::array();
  for (const BuiltinMemberRecord& m : b->per_member) {
    Json e = Json::object();
    e.set("member", Json::string(m.member));
    e.set("checked", Json::number(m.checked));
    e.set("not_derived", Json::number(m.undefined));
    e.set("mismatches", Json::number(m.mismatches));
    e.set("known", Json::number(m.known));
    e.set("max_ulps", Json::number(static_cast<double>(m.max_ulps)));
    e.set("max_bound_used", Json::number(m.max_bound_used));
    per_member.push(std::move(e));
  }
  j.set("per_member", std::move(per_member));
  return j;
}

Json record_json(const ComparisonRecord& r) {
  const CaseInfo& c = r.case_info;
  Json j = Json::object();
  j.set("case", Json::string(c.name));
  j.set("case_file", Json::string(c.path));
  j.set("description", Json::string(c.description));
  j.set("tags", string_array(c.tags));
  j.set("features", string_array(c.features));
  j.set("case_probes", Json::number(c.probes));
  j.set("status", Json::string(status_name(r.status)));
  j.set("message", Json::string(r.message));
  j.set("threshold", Json::number(r.tolerance.threshold));
  j.set("edge", Json::number(r.tolerance.edge));
  j.set("expected", render_json(r.expected));
  j.set("actual", render_json(r.actual));
  j.set("stats", r.compared ? stats_json(r.stats) : Json::null());
  j.set("compare_seconds", Json::number(r.compare_seconds));
  j.set("heatmap", text_or_null(r.heatmap));
  j.set("error_mask", text_or_null(r.error_mask));
  j.set("probes", probes_json(r.probes));
  j.set("builtin_state", builtin_state_json(r.builtin_state));
  Json deviation = Json::null();
  if (!r.deviation_reason.empty()) {
    deviation = Json::object();
    deviation.set("reason", Json::string(r.deviation_reason));
    deviation.set("evidence", Json::string(r.deviation_evidence));
  }
  j.set("known_deviation", std::move(deviation));
  return j;
}

Json shard_json(const ShardInfo& shard) {
  Json j = Json::object();
  j.set("index", Json::number(shard.index));
  j.set("count", Json::number(shard.count));
  return j;
}

// The shards `glconform merge` joined into this report.
Json merged_shards_json(const RunReport& report) {
  Json list = Json::array();
  for (const MergedShard& m : report.merged_shards) {
    Json e = Json::object();
    e.set("dir", Json::string(m.dir));
    e.set("shard", shard_json(m.shard));
    e.set("command", Json::string(m.command));
    e.set("started_utc", Json::string(m.started_utc));
    e.set("elapsed_seconds", Json::number(m.elapsed_seconds));
    e.set("cases", Json::number(m.cases));
    list.push(std::move(e));
  }
  return list;
}

Json texts_json(const std::vector<std::string>& texts) {
  Json list = Json::array();
  for (const std::string& t : texts) list.push(Json::string(t));
  return list;
}

Json selection_json(const SelectionInfo& s) {
  Json j = Json::object();
  j.set("paths", texts_json(s.paths));
  j.set("cases_root", Json::string(s.cases_root));
  j.set("backends", texts_json(s.backends));
  j.set("filter", Json::string(s.filter));
  return j;
}

Json counts_json(const RunReport& report) {
  std::map<Status, int> counts;
  for (const ComparisonRecord& r : report.records) ++counts[r.status];
  Json j = Json::object();
  for (const Status s : kAllStatuses) j.set(status_name(s), Json::number(counts[s]));
  return j;
}

}  // namespace

std::string results_json(const RunReport& report) {
  Json j = Json::object();
  j.set("tool", Json::string("glconform"));
  j.set("complete", Json::boolean(report.complete));
  j.set("command", Json::string(report.command));
  if (!report.headline.empty()) j.set("headline", Json::string(report.headline));
  j.set("started_utc", Json::string(report.started_utc));
  j.set("elapsed_seconds", Json::number(report.elapsed_seconds));
  j.set("cases_total", Json::number(report.cases_total));
  j.set("cases_done", Json::number(report.cases_done));
  if (report.shard) j.set("shard", shard_json(*report.shard));
  if (!report.merged_shards.empty()) j.set("merged_shards", merged_shards_json(report));
  if (report.selection) j.set("selection", selection_json(*report.selection));
  j.set("counts", counts_json(report));
  Json coverage = Json::array();
  for (const CoverageRow& row : coverage_rows(report)) {
    Json r = Json::object();
    r.set("feature", Json::string(row.feature));
    r.set("cases", Json::number(row.cases));
    r.set("probed_cases", Json::number(row.probed_cases));
    r.set("probes", Json::number(row.probes));
    coverage.push(std::move(r));
  }
  j.set("coverage", std::move(coverage));
  Json results = Json::array();
  for (const ComparisonRecord& r : report.records) results.push(record_json(r));
  j.set("results", std::move(results));
  return j.dump() + "\n";
}

}  // namespace glc
