#include "harness/grade/grade_csv.h"

#include <string_view>

#include "harness/grade/grade_text.h"

namespace glc {

std::string csv_field(const std::string& raw) {
  // A spreadsheet runs a cell that starts with = + - @ (or a tab or CR before one) as a
  // formula: a student id "=HYPERLINK(...)" would. A leading ' makes it text, as spreadsheet-safe
  // CSV writers do; no number this file writes starts with one of these.
  const bool formula =
      !raw.empty() && std::string_view("=+-@\t\r").find(raw.front()) != std::string_view::npos;
  const std::string text = formula ? "'" + raw : raw;
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1, std::vector<std::string>(1));
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"')
        rows.back().back() += text[++i];
      else if (c == '"')
        quoted = false;
      else
        rows.back().back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      rows.back().emplace_back();
    } else if (c == '\n') {
      rows.emplace_back(1);
    } else if (c != '\r') {
      rows.back().back() += c;
    }
  }
  if (rows.back().size() == 1 && rows.back()[0].empty()) rows.pop_back();
  return rows;
}

namespace {

std::string row(const std::vector<std::string>& fields) {
  std::string line;
  for (const std::string& f : fields) line += (line.empty() ? "" : ",") + csv_field(f);
  return line + "\r\n";
}

}  // namespace

std::vector<std::string> class_csv_header(const Rubric& rubric) {
  std::vector<std::string> header = {"student", "points", "max_points", "percent", "status"};
  for (const RubricItem& item : rubric.items) {
    header.push_back(item.loaded.name);
    header.push_back(item.loaded.name + " max LSB");
    header.push_back(item.loaded.name + " points");
    header.push_back(item.loaded.name + " diagnosis");
  }
  header.push_back("note");
  return header;
}

std::string class_csv(const Rubric& rubric, const std::vector<StudentGrade>& grades) {
  std::string text = row(class_csv_header(rubric));
  for (const StudentGrade& g : grades) {
    std::vector<std::string> fields = {g.student, points_text(g.points), points_text(g.max_points),
                                       percent_text(g.percent()), grade_status_name(g.status)};
    for (const ItemGrade& item : g.items) {
      fields.push_back(item.passed ? "pass" : "fail");
      fields.push_back(item.max_difference < 0 ? "" : std::to_string(item.max_difference));
      fields.push_back(points_text(item.points));
      std::string names;
      for (const std::string& name : item.diagnosis) names += (names.empty() ? "" : " ") + name;
      fields.push_back(names);
    }
    fields.push_back(g.note);
    text += row(fields);
  }
  return text;
}

}  // namespace glc
