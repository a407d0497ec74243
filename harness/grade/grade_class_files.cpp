#include "harness/grade/grade_class_files.h"

#include <filesystem>

#include "harness/grade/grade_csv.h"
#include "harness/grade/grade_index.h"
#include "harness/image/atomic_file.h"
#include "harness/text/json.h"

namespace glc {

std::string class_record_json(const std::vector<StudentGrade>& grades, const ClassShard& shard) {
  Json students = Json::array();
  for (const StudentGrade& g : grades) students.push(Json::string(g.student));
  Json record = Json::object();
  record.set("format", Json::string("glconform-class"));
  record.set("shard", Json::object()
                          .set("index", Json::number(shard.index))
                          .set("count", Json::number(shard.count)));
  record.set("students", std::move(students));
  return record.dump(2) + "\n";
}

void write_class_files(const Rubric& rubric, const std::string& out_dir,
                       const std::vector<StudentGrade>& grades, const ClassShard& shard) {
  const std::filesystem::path out(out_dir);
  write_file_atomically((out / "class.csv").string(), class_csv(rubric, grades));
  write_file_atomically((out / "index.html").string(), class_index_html(rubric, grades));
  write_file_atomically((out / kClassRecordFile).string(), class_record_json(grades, shard));
}

}  // namespace glc
