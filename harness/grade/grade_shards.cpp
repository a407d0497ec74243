#include "harness/grade/grade_shards.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "harness/case/load_case.h"
#include "harness/grade/grade_csv.h"
#include "harness/grade/grade_layout.h"
#include "harness/grade/grade_merge.h"
#include "harness/report/json_fields.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

struct Record {
  ClassShard shard{};
  std::vector<std::string> students{};
};

Record read_record(const std::string& path) {
  const JsonFields f(path);
  YAML::Node root;
  try {
    root = YAML::Load(read_all_text(path));
  } catch (const YAML::ParserException& e) {
    throw CaseError(path, e.mark.line + 1, e.mark.column + 1, "not JSON: " + e.msg);
  }
  if (!root.IsMap()) f.fail(root, "expected the object glconform grade writes as grade.json");
  if (f.text(root, "format") != "glconform-class")
    f.fail(root["format"], "\"format\" must be \"glconform-class\"");
  const YAML::Node shard = f.member(root, "shard", "the shard this folder holds");
  Record r;
  r.shard.index = f.integer(shard, "index");
  r.shard.count = f.integer(shard, "count");
  if (r.shard.count < 1 || r.shard.index < 1 || r.shard.index > r.shard.count)
    f.fail(shard, "the shard must be I of N with 1 <= I <= N, found " +
                      std::to_string(r.shard.index) + " of " + std::to_string(r.shard.count));
  r.students = f.texts(root, "students");
  return r;
}

std::string shard_text(const ClassShard& s) {
  return std::to_string(s.index) + "/" + std::to_string(s.count);
}

bool same_folder(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec);
}

// `from` placed at `to`, file by file: a hard link, or a copy where the file system refuses one.
void place_tree(const fs::path& from, const fs::path& to) {
  fs::remove_all(to);
  fs::create_directories(to);
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(from)) {
    const fs::path target = to / fs::relative(e.path(), from);
    if (e.is_directory()) {
      fs::create_directories(target);
      continue;
    }
    std::error_code ec;
    fs::create_hard_link(e.path(), target, ec);
    if (ec) fs::copy_file(e.path(), target, fs::copy_options::overwrite_existing);
  }
}

}  // namespace

bool is_class_folder(const std::string& dir) {
  std::error_code ec;
  return fs::is_regular_file(fs::path(dir) / kClassRecordFile, ec);
}

ClassFolder read_class_folder(const Rubric& rubric, const std::string& dir) {
  const fs::path record = fs::path(dir) / kClassRecordFile;
  const fs::path csv = fs::path(dir) / "class.csv";
  std::error_code ec;
  if (!fs::is_regular_file(record, ec))
    throw std::invalid_argument(dir + ": no " + kClassRecordFile +
                                " (not a class folder `glconform grade --out` wrote)");
  if (!fs::is_regular_file(csv, ec)) throw std::invalid_argument(dir + ": no class.csv");
  const Record r = read_record(record.string());
  ClassFolder folder;
  folder.dir = dir;
  folder.shard = r.shard;
  const auto rows = parse_csv(read_all_text(csv));
  if (rows.empty() || rows.front() != class_csv_header(rubric))
    throw std::invalid_argument(csv.string() +
                                ": its columns are not those of the rubric's items; was the "
                                "class graded with this rubric?");
  const std::set<std::string> listed(r.students.begin(), r.students.end());
  for (std::size_t i = 1; i < rows.size(); ++i) {
    std::vector<std::string> row = rows[i];
    if (row.empty()) continue;
    row[0] = student_id_of_field(row[0]);
    std::optional<StudentGrade> g = grade_of_csv_row(rubric, row);
    if (!g)
      throw std::invalid_argument(csv.string() + ":" + std::to_string(i + 1) +
                                  ": not a row of this rubric's class.csv");
    if (!listed.count(g->student))
      throw std::invalid_argument(csv.string() + ":" + std::to_string(i + 1) + ": student '" +
                                  g->student + "' is not listed in " + record.string());
    folder.grades.push_back(std::move(*g));
  }
  if (folder.grades.size() != listed.size())
    throw std::invalid_argument(record.string() + " lists " + std::to_string(listed.size()) +
                                " students, class.csv has " + std::to_string(folder.grades.size()) +
                                " rows");
  return folder;
}

void check_class_folders(const std::vector<ClassFolder>& folders, const std::string& out_dir) {
  if (folders.empty()) throw std::invalid_argument("no class folders given");
  const int count = folders.front().shard.count;
  std::map<int, std::string> by_index;
  std::map<std::string, std::string> owner;
  for (const ClassFolder& f : folders) {
    if (same_folder(f.dir, out_dir))
      throw std::invalid_argument("--out " + out_dir +
                                  " is one of the shards; merge into a new "
                                  "folder");
    if (f.shard.count != count)
      throw std::invalid_argument(
          f.dir + " holds shard " + shard_text(f.shard) + ", " + folders.front().dir + " shard " +
          shard_text(folders.front().shard) + ": not the shards of one split");
    const auto [at, fresh] = by_index.emplace(f.shard.index, f.dir);
    if (!fresh)
      throw std::invalid_argument("shard " + shard_text(f.shard) + " given twice: " + at->second +
                                  " and " + f.dir);
    for (const StudentGrade& g : f.grades) {
      const auto [seen, first] = owner.emplace(g.student, f.dir);
      if (!first)
        throw std::invalid_argument("student '" + g.student + "' is in " + seen->second +
                                    " and in " + f.dir);
      std::error_code ec;
      if (!fs::is_directory(student_folder(f.dir, g.student), ec))
        throw std::invalid_argument(f.dir + ": no folder for student '" + g.student + "'");
    }
  }
  std::string missing;
  for (int i = 1; i <= count; ++i)
    if (!by_index.count(i)) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
  if (!missing.empty())
    throw std::invalid_argument("shard " + missing + " of " + std::to_string(count) +
                                " missing: merge needs every shard of the class");
}

std::vector<StudentGrade> merge_class_folders(const Rubric& rubric,
                                              const std::vector<ClassFolder>& folders,
                                              const std::string& out_dir) {
  std::vector<StudentGrade> grades;
  fs::create_directories(out_dir);
  for (const ClassFolder& f : folders)
    for (const StudentGrade& g : f.grades) {
      place_tree(student_folder(f.dir, g.student), student_folder(out_dir, g.student));
      std::error_code ec;
      if (fs::is_directory(staff_folder(f.dir, g.student), ec))
        place_tree(staff_folder(f.dir, g.student), staff_folder(out_dir, g.student));
      grades.push_back(g);
    }
  std::sort(grades.begin(), grades.end(),
            [](const StudentGrade& a, const StudentGrade& b) { return a.student < b.student; });
  write_class_files(rubric, out_dir, grades, ClassShard{});
  return grades;
}

}  // namespace glc
