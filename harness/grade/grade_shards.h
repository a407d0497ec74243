// `glconform merge CLASS_DIR... --rubric RUBRIC --out DIR`: the class folders of `glconform grade
// --shard I/N` runs (a CI matrix or a job array each grading part of a class), combined into the
// folder one run over the whole class would have written: every student's folders, and
// class.csv, index.html and grade.json over all rows. Every shard is read and the set checked
// before anything is written.
#pragma once

#include <string>
#include <vector>

#include "harness/grade/grade_class_files.h"
#include "harness/grade/grade_rubric.h"
#include "harness/grade/grade_student.h"

namespace glc {

struct ClassFolder {
  std::string dir{};
  ClassShard shard{};
  std::vector<StudentGrade> grades{};  // its class.csv's rows, in file order
};

// True when DIR holds a class folder's record (DIR/grade.json).
bool is_class_folder(const std::string& dir);

// DIR/grade.json and DIR/class.csv read back. Throws std::invalid_argument (a CaseError at the
// place in grade.json) when either is missing or malformed, or when class.csv's columns are
// not the rubric's.
ClassFolder read_class_folder(const Rubric& rubric, const std::string& dir);

// Throws std::invalid_argument, naming the folders, when the set is not the shards of one class:
// shards of different counts, a shard given twice or missing, a student in two shards or
// without its folders, a row grade.json does not list, or an out_dir that is one of the shards.
void check_class_folders(const std::vector<ClassFolder>& folders, const std::string& out_dir);

// Places every student's folders under out_dir (hard links where the file system allows, copies
// elsewhere), then writes the class files as for 1/1. Returns the grades, sorted by id. Throws
// std::runtime_error for a file that could not be written.
std::vector<StudentGrade> merge_class_folders(const Rubric& rubric,
                                              const std::vector<ClassFolder>& folders,
                                              const std::string& out_dir);

}  // namespace glc
