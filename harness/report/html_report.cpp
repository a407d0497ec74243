#include "harness/report/html_report.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "harness/report/coverage.h"
#include "harness/report/html_assets.h"
#include "harness/report/stats_text.h"
#include "harness/report/url_path.h"
#include "harness/text/escape.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

std::string esc(const std::string& s) {
  return xml_escape(s);
}

// Every href and src of the page: the path percent-encoded, then HTML-escaped.
std::string link(const std::string& path) {
  return esc(url_path(path));
}

// A link from the page to the case file, relative so the report directory can be moved with
// the checkout.
std::string case_href(const RunReport& report, const std::string& case_path) {
  std::error_code ec;
  const fs::path rel = fs::relative(fs::absolute(case_path), fs::absolute(report.out_dir), ec);
  return ec ? case_path : rel.generic_string();
}

std::string figure(const std::string& image, const std::string& css_class,
                   const std::string& caption, const std::string& failure) {
  if (image.empty())
    return "<figure><div class=\"missing\">no image: " + esc(failure) + "</div><figcaption>" +
           esc(caption) + "</figcaption></figure>";
  return "<figure><img class=\"" + css_class + "\" src=\"" + link(image) + "\" alt=\"" +
         esc(caption) + "\" width=\"256\" loading=\"lazy\"><figcaption class=\"" + css_class +
         "\">" + esc(caption) + "</figcaption></figure>";
}

std::string chips(const CaseInfo& c) {
  std::string out = "<div class=\"chips\">";
  for (const std::string& t : c.tags) out += "<span class=\"tag\">" + esc(t) + "</span>";
  for (const std::string& f : c.features) out += "<span>" + esc(f) + "</span>";
  return out + "</div>";
}

std::string render_line(const char* side, const RenderInfo& r) {
  return std::string(side) + ": " + r.variant + " - " + r.renderer + " " + r.version + " (" +
         number_text(r.seconds * 1000, 1) + " ms)\n";
}

// The probe's mismatches, known ones and stale records, at most 12 lines of each.
std::string builtin_state_lines(const BuiltinStateRecord& b) {
  std::string text;
  const auto lines = [&](const char* what, const std::vector<std::string>& list) {
    for (std::size_t i = 0; i < list.size() && i < 12; ++i) text += what + list[i] + "\n";
    if (list.size() > 12)
      text += what + std::string("... and ") + std::to_string(list.size() - 12) +
              " more (results.json)\n";
  };
  lines("mismatch: ", b.mismatches);
  lines("known: ", b.known);
  lines("stale record: ", b.stale);
  return text;
}

std::string details(const ComparisonRecord& r) {
  std::string text = r.message + "\n";
  if (r.compared)
    text += "threshold " + std::to_string(r.tolerance.threshold) + " LSB, edge +-" +
            std::to_string(r.tolerance.edge) + " px; compare " +
            number_text(r.compare_seconds * 1000, 1) + " ms\n";
  if (!r.deviation_reason.empty())
    text += "known deviation: " + r.deviation_reason + "\nevidence: " + r.deviation_evidence + "\n";
  if (r.builtin_state) text += builtin_state_lines(*r.builtin_state);
  return text + render_line("expected", r.expected) + render_line("actual", r.actual);
}

std::string row(const RunReport& report, const ComparisonRecord& r) {
  const std::string status = status_name(r.status);
  std::string out = "<section class=\"row " + status + (fails_run(r.status) ? " failing" : "") +
                    "\"><h2><span class=\"badge\">" + status + "</span><a href=\"" +
                    link(case_href(report, r.case_info.path)) + "\">" + esc(r.case_info.name) +
                    "</a><span class=\"pair\">" + esc(r.pair()) + "</span></h2>";
  if (!r.case_info.description.empty()) out += "<div>" + esc(r.case_info.description) + "</div>";
  out += chips(r.case_info) + "<div class=\"stats\">" + esc(details(r)) + "</div>";
  // The built-in state probe compares values, not images: its lines above are the whole record.
  if (r.builtin_state) return out + "</section>\n";
  out +=
      "<div class=\"images\">" +
      figure(r.expected.image, "expected", "expected: " + r.expected.variant, r.expected.failure) +
      figure(r.actual.image, "actual", "actual: " + r.actual.variant, r.actual.failure);
  if (!r.heatmap.empty())
    out += figure(r.heatmap, "heatmap",
                  "heatmap: difference / " + std::to_string(r.stats.max_difference) +
                      " LSB, blue to red; grey = equal",
                  "");
  out += "</div>";
  if (!r.expected.image.empty() && !r.actual.image.empty())
    out += "<div><button class=\"flicker\" data-expected=\"" + link(r.expected.image) +
           "\">flicker</button> alternates expected and actual in the actual slot; click an "
           "image to zoom</div>";
  return out + "</section>\n";
}

std::string banner(const RunReport& report) {
  const bool bad = report.any_run_failure();
  std::string text = bad ? "FAIL: at least one fail, crash, timeout or unexpected pass"
                         : "PASS: every comparison passed or failed as recorded";
  if (const std::size_t n = report.unwritten.size())
    text = "FAIL: " + std::to_string(n) + (n == 1 ? " file" : " files") +
           " of this report could not be written (the run's output names them)";
  std::string cls = bad ? "bad" : "ok";
  if (!report.complete) {
    text = "INCOMPLETE: " + std::to_string(report.cases_done) + " of " +
           std::to_string(report.cases_total) + " cases so far. " + text;
    cls = "partial";
  }
  return "<div class=\"banner " + cls + "\">" + esc(text) + "</div>";
}

std::string summary_html(const RunReport& report) {
  std::map<std::string, std::map<Status, int>> counts;
  std::map<std::string, const ComparisonRecord*> worst;
  for (const ComparisonRecord& r : report.records) {
    ++counts[r.pair()][r.status];
    const ComparisonRecord*& w = worst[r.pair()];
    if (r.compared && (!w || r.stats.max_difference > w->stats.max_difference)) w = &r;
  }
  std::string out = "<table class=\"summary\"><tr><th>backend pair</th>";
  for (const Status s : kAllStatuses) out += std::string("<th>") + status_name(s) + "</th>";
  out += "<th>worst case (max difference)</th></tr>";
  for (const auto& [pair, by_status] : counts) {
    out += "<tr><td>" + esc(pair) + "</td>";
    for (const Status s : kAllStatuses) {
      const auto it = by_status.find(s);
      out += "<td>" + std::to_string(it == by_status.end() ? 0 : it->second) + "</td>";
    }
    const ComparisonRecord* w = worst[pair];
    out += "<td class=\"worst\">" +
           (w ? esc(w->case_info.name) + " (" + std::to_string(w->stats.max_difference) + " LSB)"
              : std::string("-")) +
           "</td></tr>";
  }
  return out + "</table>";
}

std::string coverage_html(const RunReport& report) {
  std::string out =
      "<table class=\"summary coverage\"><tr><th>feature</th><th>cases</th><th>with hand-derived "
      "probes</th><th>probes</th></tr>";
  for (const CoverageRow& row : coverage_rows(report))
    out += "<tr><td>" + esc(row.feature) + "</td><td>" + std::to_string(row.cases) + "</td><td>" +
           std::to_string(row.probed_cases) + "</td><td>" + std::to_string(row.probes) +
           "</td></tr>";
  return out + "</table>";
}

}  // namespace

std::vector<const ComparisonRecord*> failures_first(const RunReport& report) {
  std::vector<const ComparisonRecord*> order;
  for (const ComparisonRecord& r : report.records) order.push_back(&r);
  std::stable_sort(order.begin(), order.end(), [](const auto* a, const auto* b) {
    if (severity(a->status) != severity(b->status))
      return severity(a->status) > severity(b->status);
    if (a->stats.max_difference != b->stats.max_difference)
      return a->stats.max_difference > b->stats.max_difference;
    if (a->case_info.name != b->case_info.name) return a->case_info.name < b->case_info.name;
    return a->pair() < b->pair();
  });
  return order;
}

std::string report_html(const RunReport& report) {
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
      "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src 'self' "
      "data:; style-src 'unsafe-inline'; script-src 'unsafe-inline'\">"
      "<title>glconform report</title><style>";
  out += kReportCss;
  out += "</style></head><body data-report=\"loading\"><h1>glconform report</h1>" +
         (report.headline.empty() ? std::string() : "<h2>" + esc(report.headline) + "</h2>") +
         "<div class=\"meta\">started " + esc(report.started_utc) + ", " +
         number_text(report.elapsed_seconds, 1) + " s, " + std::to_string(report.cases_done) +
         " cases, " + std::to_string(report.records.size()) + " comparisons<br><code>" +
         esc(report.command) +
         "</code><br>Pixel positions are GL window coordinates: x right, y up from the bottom "
         "row.</div>";
  out += banner(report) + summary_html(report) + coverage_html(report);
  out +=
      "<div class=\"filters\"><button data-only=\"failing\">failures only</button><button "
      "data-only=\"all\">all</button></div>\n";
  for (const ComparisonRecord* r : failures_first(report)) out += row(report, *r);
  out += "<div id=\"zoom\"><img alt=\"zoomed\"><div class=\"info\"></div></div><script>";
  out += kReportScript;
  return out + "</script></body></html>\n";
}

}  // namespace glc
