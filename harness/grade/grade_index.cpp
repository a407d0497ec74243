#include "harness/grade/grade_index.h"

#include <algorithm>
#include <map>
#include <utility>

#include "harness/grade/grade_layout.h"
#include "harness/grade/grade_summary.h"
#include "harness/grade/grade_text.h"
#include "harness/text/escape.h"

namespace glc {
namespace {

constexpr const char* kCss =
    "body{font:14px system-ui,sans-serif;margin:1.5em;color:#222}"
    "table{border-collapse:collapse}th,td{border:1px solid #ccc;padding:3px 8px;text-align:left}"
    "th{background:#f3f3f3}td.num{text-align:right}.pass{background:#dff5df}"
    ".fail{background:#f8dada}.graded{color:#185c18}.compile_error,.missing,.timeout,.crash,"
    ".error{color:#a01010;font-weight:bold}.meta{color:#555;margin-bottom:1em}"
    ".bar{background:#5b8def;height:1em}.hist td{border:none;padding:1px 6px}";

std::string esc(const std::string& s) {
  return xml_escape(s);
}

std::string header(const Rubric& rubric) {
  std::string out = "<tr><th>student</th><th>points</th><th>max</th><th>%</th><th>status</th>";
  for (const RubricItem& item : rubric.items)
    out +=
        "<th title=\"" +
        esc(item.loaded.name + ", " + item.expected + ", " + points_text(item.points) + " points") +
        "\">" + esc(item.loaded.name) + "</th>";
  return out + "<th>note</th></tr>\n";
}

std::string item_cell(const ItemGrade& item) {
  const std::string lsb =
      item.max_difference < 0 ? "no image" : "max " + std::to_string(item.max_difference) + " LSB";
  return std::string("<td class=\"") + (item.passed ? "pass" : "fail") + "\" title=\"" + lsb +
         "\">" + (item.passed ? "pass" : "fail") + "</td>";
}

std::string student_row(const StudentGrade& g) {
  std::string out = "<tr><td><a href=\"" + esc(student_report_href(g.student)) + "\">" +
                    esc(g.student) + "</a> (<a href=\"" + esc(staff_report_href(g.student)) +
                    "\">staff</a>)</td><td class=\"num\">" + points_text(g.points) +
                    "</td><td class=\"num\">" + points_text(g.max_points) +
                    "</td><td class=\"num\">" + percent_text(g.percent()) + "</td><td class=\"" +
                    grade_status_name(g.status) + "\">" + grade_status_name(g.status) + "</td>";
  for (const ItemGrade& item : g.items) out += item_cell(item);
  return out + "<td>" + esc(g.note) + "</td></tr>\n";
}

// Students per tenth of the score (the last bucket holds 100%), as bars.
std::string histogram(const std::vector<StudentGrade>& grades) {
  std::vector<int> buckets(10, 0);
  for (const StudentGrade& g : grades)
    ++buckets[static_cast<std::size_t>(std::clamp(static_cast<int>(g.percent() / 10), 0, 9))];
  const int most = std::max(1, *std::max_element(buckets.begin(), buckets.end()));
  std::string out = "<h2>Scores</h2><table class=\"hist\">\n";
  for (std::size_t b = 0; b < buckets.size(); ++b) {
    const std::string range =
        std::to_string(b * 10) + (b == 9 ? "-100%" : "-" + std::to_string(b * 10 + 9) + "%");
    out += "<tr><td>" + range + "</td><td class=\"num\">" + std::to_string(buckets[b]) +
           "</td><td><div class=\"bar\" style=\"width:" + std::to_string(buckets[b] * 300 / most) +
           "px\"></div></td></tr>\n";
  }
  return out + "</table>\n";
}

std::string pass_rates(const Rubric& rubric, const std::vector<StudentGrade>& grades) {
  std::string out =
      "<h2>Items</h2><table>\n<tr><th>item</th><th>visibility</th><th>points</th><th>passed</th>"
      "<th>pass rate</th></tr>\n";
  for (std::size_t i = 0; i < rubric.items.size(); ++i) {
    int passed = 0;
    for (const StudentGrade& g : grades) passed += i < g.items.size() && g.items[i].passed;
    const double rate = grades.empty() ? 0 : 100.0 * passed / static_cast<double>(grades.size());
    out += "<tr><td>" + esc(rubric.items[i].name) + "</td><td>" +
           visibility_name(rubric.items[i].visibility) + "</td><td class=\"num\">" +
           points_text(rubric.items[i].points) + "</td><td class=\"num\">" +
           std::to_string(passed) + " of " + std::to_string(grades.size()) +
           "</td><td class=\"num\">" + percent_text(rate) + "%</td></tr>\n";
  }
  return out + "</table>\n";
}

// The mistakes diagnosed most often over the class's failing items, most common first.
std::string common_diagnoses(const std::vector<StudentGrade>& grades) {
  std::map<std::string, int> counts;
  for (const StudentGrade& g : grades)
    for (const ItemGrade& item : g.items)
      for (const std::string& mistake : item.diagnosis) ++counts[mistake];
  if (counts.empty()) return "";
  std::vector<std::pair<std::string, int>> sorted(counts.begin(), counts.end());
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  std::string out =
      "<h2>Most common diagnoses</h2><table>\n<tr><th>mistake</th><th>items</th></tr>\n";
  for (const auto& [mistake, count] : sorted)
    out += "<tr><td>" + esc(mistake) + "</td><td class=\"num\">" + std::to_string(count) +
           "</td></tr>\n";
  return out + "</table>\n";
}

}  // namespace

std::string class_index_html(const Rubric& rubric, const std::vector<StudentGrade>& grades) {
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
      "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
      "style-src 'unsafe-inline'\"><title>" +
      esc(rubric.title) + "</title><style>" + kCss + "</style></head><body><h1>" +
      esc(rubric.title) + "</h1><div class=\"meta\">" + esc(summary_text(summarize(grades))) +
      "<br>rubric: " + esc(rubric.path) +
      "; each item passes when the comparer passes it (differences within the threshold, or "
      "excused on edges). Hover an item for its largest difference.</div>\n" +
      histogram(grades) + pass_rates(rubric, grades) + common_diagnoses(grades) +
      "<h2>Students</h2><table>\n" + header(rubric);
  for (const StudentGrade& g : grades) out += student_row(g);
  return out + "</table></body></html>\n";
}

}  // namespace glc
