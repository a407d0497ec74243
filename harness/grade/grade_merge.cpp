#include "harness/grade/grade_merge.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <set>
#include <string_view>

#include "harness/grade/grade_csv.h"
#include "harness/grade/grade_layout.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

std::optional<GradeStatus> status_named(const std::string& name) {
  for (const GradeStatus s :
       {GradeStatus::missing, GradeStatus::compile_error, GradeStatus::timeout, GradeStatus::crash,
        GradeStatus::error, GradeStatus::graded})
    if (name == grade_status_name(s)) return s;
  return std::nullopt;
}

double number_or_zero(const std::string& text) {
  try {
    return std::stod(text);
  } catch (const std::exception&) {
    return 0;
  }
}

// The fields class_csv writes per rubric item, after the five of the student.
constexpr std::size_t kItemFields = 4;

// The mistake names of a "<case> diagnosis" field.
std::vector<std::string> names_of(const std::string& field) {
  std::vector<std::string> names;
  std::string name;
  for (const char c : field + " ") {
    if (c != ' ') {
      name += c;
    } else if (!name.empty()) {
      names.push_back(name);
      name.clear();
    }
  }
  return names;
}

}  // namespace

std::optional<StudentGrade> grade_of_csv_row(const Rubric& rubric,
                                             const std::vector<std::string>& row) {
  const std::size_t items = rubric.items.size();
  if (row.size() != 6 + kItemFields * items) return std::nullopt;
  const std::optional<GradeStatus> status = status_named(row[4]);
  if (!status || !is_student_id(row[0])) return std::nullopt;
  StudentGrade g;
  g.student = row[0];
  g.points = number_or_zero(row[1]);
  g.max_points = rubric.max_points();
  g.status = *status;
  g.note = g.note_detail = row.back();
  for (std::size_t i = 0; i < items; ++i) {
    const std::size_t at = 5 + kItemFields * i;
    ItemGrade item;
    item.passed = row[at] == "pass";
    item.status = item.passed ? Status::pass : Status::fail;
    const std::string& lsb = row[at + 1];
    item.max_difference = lsb.empty() ? -1 : static_cast<int>(number_or_zero(lsb));
    item.points = number_or_zero(row[at + 2]);
    const double max_points = rubric.items[i].points;
    item.share = max_points > 0 ? item.points / max_points : 0;
    item.diagnosis = names_of(row[at + 3]);
    g.items.push_back(item);
  }
  return g;
}

std::string read_all_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string student_id_of_field(const std::string& field) {
  return field.size() > 1 && field.front() == '\'' &&
                 std::string_view("=+-@\t\r").find(field[1]) != std::string_view::npos
             ? field.substr(1)
             : field;
}

MergedClass merge_with_earlier(const Rubric& rubric, const std::string& out_dir,
                               std::vector<StudentGrade> graded) {
  MergedClass merged;
  std::set<std::string> now;
  for (const StudentGrade& g : graded) now.insert(g.student);
  const fs::path csv = fs::path(out_dir) / "class.csv";
  std::error_code ec;
  if (fs::is_regular_file(csv, ec)) {
    const auto rows = parse_csv(read_all_text(csv));
    const bool same_columns = !rows.empty() && rows.front() == class_csv_header(rubric);
    for (std::size_t r = 1; r < rows.size(); ++r) {
      std::vector<std::string> row = rows[r];
      if (row.empty()) continue;
      row[0] = student_id_of_field(row[0]);
      if (now.count(row[0])) continue;
      std::optional<StudentGrade> earlier =
          same_columns ? grade_of_csv_row(rubric, row) : std::nullopt;
      if (earlier && fs::is_directory(student_folder(out_dir, earlier->student), ec)) {
        graded.push_back(std::move(*earlier));
        ++merged.kept;
      } else {
        ++merged.dropped;
      }
    }
  }
  std::sort(graded.begin(), graded.end(),
            [](const StudentGrade& a, const StudentGrade& b) { return a.student < b.student; });
  merged.grades = std::move(graded);
  return merged;
}

std::vector<std::string> remove_stale_folders(const std::string& out_dir,
                                              const std::vector<StudentGrade>& grades) {
  std::set<std::string> listed;
  for (const StudentGrade& g : grades) listed.insert(g.student);
  std::vector<fs::path> stale;
  std::set<std::string> removed;
  for (const char* kind : {kStudentsFolder, kStaffFolder}) {
    std::error_code ec;
    for (fs::directory_iterator it(fs::path(out_dir) / kind, ec), end; !ec && it != end;
         it.increment(ec))
      if (!listed.count(it->path().filename().string())) stale.push_back(it->path());
  }
  for (const fs::path& folder : stale) {
    std::error_code ec;
    fs::remove_all(folder, ec);
    removed.insert(folder.filename().string());
  }
  return {removed.begin(), removed.end()};
}

}  // namespace glc
