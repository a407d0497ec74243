// Regrading into a class folder that holds an earlier grading (examples/grading/README.md
// "Regrading"): the students graded now replace their rows of class.csv and their folders; the
// rows of the others stay when the earlier class.csv has the same columns (the same rubric
// items) and their folder DIR/students/<id>/ is still there. A folder that no row of the new
// class.csv lists (the rubric's items changed, or its row was removed) is deleted, so no folder
// claims results class.csv does not.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "harness/grade/grade_rubric.h"
#include "harness/grade/grade_student.h"

namespace glc {

struct MergedClass {
  std::vector<StudentGrade> grades{};  // sorted by student id, byte by byte
  int kept = 0;                        // earlier rows kept
  int dropped = 0;                     // earlier rows dropped (other columns, no folder)
};

// `graded` and the rows of OUT/class.csv, read back (items' pass, points, largest difference,
// status, note), for students not in `graded`.
MergedClass merge_with_earlier(const Rubric& rubric, const std::string& out_dir,
                               std::vector<StudentGrade> graded);

// A row of class.csv (grade_csv.h) read back as a grade: the items' verdict, points, largest
// difference and diagnosis, the status and note; nullopt when the row does not fit the rubric.
std::optional<StudentGrade> grade_of_csv_row(const Rubric& rubric,
                                             const std::vector<std::string>& row);

// The student id a class.csv field holds: class_csv prefixes a formula-like id with '.
std::string student_id_of_field(const std::string& field);

// The whole file as bytes; "" when it cannot be read.
std::string read_all_text(const std::filesystem::path& path);

// Deletes OUT/students/<id> and OUT/staff/<id> for each folder there whose id is not in
// `grades`. Returns the ids deleted.
std::vector<std::string> remove_stale_folders(const std::string& out_dir,
                                              const std::vector<StudentGrade>& grades);

}  // namespace glc
