#include "harness/grade/grade_index.h"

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
    ".error{color:#a01010;font-weight:bold}.meta{color:#555;margin-bottom:1em}";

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
                    esc(g.student) + "</a></td><td class=\"num\">" + points_text(g.points) +
                    "</td><td class=\"num\">" + points_text(g.max_points) +
                    "</td><td class=\"num\">" + percent_text(g.percent()) + "</td><td class=\"" +
                    grade_status_name(g.status) + "\">" + grade_status_name(g.status) + "</td>";
  for (const ItemGrade& item : g.items) out += item_cell(item);
  return out + "<td>" + esc(g.note) + "</td></tr>\n";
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
      "excused on edges). Hover an item for its largest difference.</div><table>\n" +
      header(rubric);
  for (const StudentGrade& g : grades) out += student_row(g);
  return out + "</table></body></html>\n";
}

}  // namespace glc
