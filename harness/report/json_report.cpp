#include "harness/report/json_report.h"

#include <cmath>
#include <cstdio>
#include <map>

#include "harness/report/stats_text.h"
#include "harness/text/escape.h"

namespace glc {
namespace {

std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string string_array(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + json_string(items[i]);
  return out + "]";
}

std::string rgba_array(const std::array<std::uint8_t, 4>& c) {
  return "[" + std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]) +
         ", " + std::to_string(c[3]) + "]";
}

std::string render_json(const RenderInfo& r) {
  return "{\"variant\": " + json_string(r.variant) + ", \"renderer\": " + json_string(r.renderer) +
         ", \"version\": " + json_string(r.version) + ", \"seconds\": " + number(r.seconds) +
         ", \"image\": " + (r.image.empty() ? "null" : json_string(r.image)) +
         ", \"failure\": " + (r.failure.empty() ? "null" : json_string(r.failure)) + "}";
}

std::string stats_json(const CompareStats& s) {
  return "{\"max_difference\": " + std::to_string(s.max_difference) +
         ", \"worst_pixel\": {\"x\": " + std::to_string(s.worst.x) +
         ", \"y\": " + std::to_string(s.worst.y) +
         ", \"coordinates\": \"GL window, y up\", \"expected\": " + rgba_array(s.worst.expected) +
         ", \"actual\": " + rgba_array(s.worst.actual) + "}, \"mean\": " + number(s.mean) +
         ", \"rmse\": " + number(s.rmse) + ", \"psnr\": " + number(s.psnr) +
         ", \"compared\": " + std::to_string(s.compared) +
         ", \"undefined\": " + std::to_string(s.undefined) +
         ", \"over_threshold\": " + std::to_string(s.over_threshold) +
         ", \"edge_excused\": " + std::to_string(s.edge_excused) +
         ", \"failing\": " + std::to_string(s.failing) +
         ", \"coverage_mismatch\": " + std::to_string(s.coverage_mismatch) +
         ", \"failing_share\": " + number(s.failing_share()) + "}";
}

std::string record_json(const ComparisonRecord& r) {
  const CaseInfo& c = r.case_info;
  std::string out =
      "    {\"case\": " + json_string(c.name) + ", \"case_file\": " + json_string(c.path) +
      ", \"description\": " + json_string(c.description) + ", \"tags\": " + string_array(c.tags) +
      ", \"features\": " + string_array(c.features);
  out += ",\n     \"status\": " + json_string(status_name(r.status)) +
         ", \"message\": " + json_string(r.message) +
         ", \"threshold\": " + std::to_string(r.tolerance.threshold) +
         ", \"edge\": " + std::to_string(r.tolerance.edge);
  out += ",\n     \"expected\": " + render_json(r.expected);
  out += ",\n     \"actual\": " + render_json(r.actual);
  out += ",\n     \"stats\": " + (r.compared ? stats_json(r.stats) : std::string("null"));
  out += ",\n     \"compare_seconds\": " + number(r.compare_seconds) +
         ", \"heatmap\": " + (r.heatmap.empty() ? "null" : json_string(r.heatmap)) +
         ", \"error_mask\": " + (r.error_mask.empty() ? "null" : json_string(r.error_mask));
  out += ",\n     \"known_deviation\": " +
         (r.deviation_reason.empty()
              ? std::string("null")
              : "{\"reason\": " + json_string(r.deviation_reason) +
                    ", \"evidence\": " + json_string(r.deviation_evidence) + "}");
  return out + "}";
}

std::string counts_json(const RunReport& report) {
  std::map<Status, int> counts;
  for (const ComparisonRecord& r : report.records) ++counts[r.status];
  std::string out = "{";
  for (const Status s : kAllStatuses)
    out += std::string(s == Status::pass ? "" : ", ") + json_string(status_name(s)) + ": " +
           std::to_string(counts[s]);
  return out + "}";
}

}  // namespace

std::string results_json(const RunReport& report) {
  std::string out = "{\n  \"tool\": \"glconform\",\n";
  out += "  \"complete\": " + std::string(report.complete ? "true" : "false") + ",\n";
  out += "  \"command\": " + json_string(report.command) + ",\n";
  if (!report.headline.empty()) out += "  \"headline\": " + json_string(report.headline) + ",\n";
  out += "  \"started_utc\": " + json_string(report.started_utc) + ",\n";
  out += "  \"elapsed_seconds\": " + number(report.elapsed_seconds) + ",\n";
  out += "  \"cases_total\": " + std::to_string(report.cases_total) + ",\n";
  out += "  \"cases_done\": " + std::to_string(report.cases_done) + ",\n";
  out += "  \"counts\": " + counts_json(report) + ",\n";
  out += "  \"results\": [\n";
  for (std::size_t i = 0; i < report.records.size(); ++i)
    out += record_json(report.records[i]) + (i + 1 < report.records.size() ? ",\n" : "\n");
  return out + "  ]\n}\n";
}

}  // namespace glc
