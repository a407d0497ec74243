#include "harness/grade/grade_student_view.h"

#include <fstream>
#include <iterator>
#include <stdexcept>

#include "harness/grade/grade_feedback.h"
#include "harness/grade/grade_gradescope.h"
#include "harness/image/atomic_file.h"
#include "harness/text/escape.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

constexpr const char* kCss =
    "body{font:14px system-ui,sans-serif;margin:1.5em;color:#222;max-width:60em}"
    "h2{font-size:1.1em;margin:1.5em 0 .3em}.pass{color:#185c18}.fail{color:#a01010}"
    "pre{background:#f6f6f6;padding:.6em;overflow:auto}figure{display:inline-block;margin:0 1em "
    "0 0}figcaption{text-align:center;color:#555}img{image-rendering:pixelated;width:192px;"
    "border:1px solid #ccc}.feedback{background:#fff7d6;padding:.4em}";

// The student's copy of an item's images: images/item<N>/<role>.png.
struct ImageCopy {
  std::string staff{};    // relative to the staff folder, "" when there is none
  std::string student{};  // relative to the student's folder
  const char* caption = "";
};

std::vector<ImageCopy> images_of(const RubricItem& item, const ComparisonRecord& record,
                                 std::size_t index) {
  if (!shows_details(item.visibility)) return {};
  const std::string folder = "images/item" + std::to_string(index + 1) + "/";
  std::vector<ImageCopy> out;
  const auto add = [&](const std::string& staff, const char* file, const char* caption) {
    if (!staff.empty()) out.push_back({staff, folder + file, caption});
  };
  add(record.expected.image, "reference.png", "Reference");
  add(record.actual.image, "yours.png", "Yours");
  add(record.heatmap, "difference.png", "Difference");
  return out;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot be read");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string item_html(const Rubric& rubric, const StudentGrade& grade, std::size_t i) {
  const ItemGrade& g = grade.items[i];
  const bool details = shows_details(rubric.items[i].visibility);
  std::string out = "<h2>" + std::to_string(i + 1) + ". " + xml_escape(item_label(rubric, i));
  if (details)
    out +=
        std::string(" <span class=\"") + (g.passed ? "pass\">passed" : "fail\">failed") + "</span>";
  out += "</h2>\n<p>" + xml_escape(item_text(rubric, grade, i)) + "</p>\n";
  if (details && !g.feedback.empty())
    out += "<p class=\"feedback\">" + xml_escape(g.feedback) + "</p>\n";
  if (i < grade.records.size())
    for (const ImageCopy& image : images_of(rubric.items[i], grade.records[i], i))
      out += "<figure><img src=\"" + xml_escape(image.student) + "\" alt=\"" + image.caption +
             "\"><figcaption>" + image.caption + "</figcaption></figure>";
  return out + "\n";
}

}  // namespace

std::string student_report_html(const Rubric& rubric, const StudentGrade& grade) {
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
      "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src 'self' "
      "data:; style-src 'unsafe-inline'\"><title>" +
      xml_escape(rubric.title) + "</title><style>" + kCss + "</style></head><body><h1>" +
      xml_escape(rubric.title) + "</h1>\n<p><strong>" + xml_escape(score_text(rubric, grade)) +
      "</strong></p>\n";
  const std::string status = status_text(rubric, grade);
  if (!status.empty()) out += "<p class=\"fail\">" + xml_escape(status) + "</p>\n";
  if (!grade.compile_log.empty())
    out += "<h2>The compiler's log</h2>\n<pre>" + xml_escape(grade.compile_log) + "</pre>\n";
  for (std::size_t i = 0; i < rubric.items.size() && i < grade.items.size(); ++i)
    out += item_html(rubric, grade, i);
  return out + "</body></html>\n";
}

void write_student_folder(const Rubric& rubric, const StudentGrade& grade,
                          const fs::path& staff_dir, const fs::path& student_dir) {
  for (std::size_t i = 0; i < rubric.items.size() && i < grade.records.size(); ++i)
    for (const ImageCopy& image : images_of(rubric.items[i], grade.records[i], i))
      write_file_atomically((student_dir / image.student).string(),
                            read_bytes(staff_dir / image.staff));
  write_file_atomically((student_dir / "results.json").string(),
                        gradescope_results_json(rubric, grade));
  write_file_atomically((student_dir / "report.html").string(), student_report_html(rubric, grade));
}

}  // namespace glc
