// DIR/index.html: the class on one static page (no script, no network): the summary, then one
// row per student with the score, the status and each item's pass or fail, linking the
// student's report.html under students/ (grade_layout.h).
#pragma once

#include <string>
#include <vector>

#include "harness/grade/grade_rubric.h"
#include "harness/grade/grade_student.h"

namespace glc {

std::string class_index_html(const Rubric& rubric, const std::vector<StudentGrade>& grades);

}  // namespace glc
