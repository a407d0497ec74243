// The class files `glconform grade --out DIR` writes beside the student folders (grade_layout.h),
// each atomically: DIR/class.csv (grade_csv.h), DIR/index.html (grade_index.h) and DIR/grade.json,
// which records the shard the folder holds (`--shard I/N`, 1/1 for a whole class) and its
// students, so `glconform merge` can check that a set of class folders is the shards of one
// class (grade_shards.h).
#pragma once

#include <string>
#include <vector>

#include "harness/grade/grade_rubric.h"
#include "harness/grade/grade_student.h"

namespace glc {

inline constexpr const char* kClassRecordFile = "grade.json";

struct ClassShard {
  int index = 1;  // 1-based
  int count = 1;
};

// Throws std::runtime_error naming the file that could not be written.
void write_class_files(const Rubric& rubric, const std::string& out_dir,
                       const std::vector<StudentGrade>& grades, const ClassShard& shard);

// DIR/grade.json's text.
std::string class_record_json(const std::vector<StudentGrade>& grades, const ClassShard& shard);

}  // namespace glc
