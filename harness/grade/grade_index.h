// DIR/index.html, for staff: the class on one static page (no script, no network): the
// summary, a histogram of the scores, each item's pass rate, the most common diagnoses (once
// items carry them), then one row per student with the score, the status and each item's pass
// or fail, linking the student's report.html under students/ and the staff's under staff/
// (grade_layout.h).
#pragma once

#include <string>
#include <vector>

#include "harness/grade/grade_rubric.h"
#include "harness/grade/grade_student.h"

namespace glc {

std::string class_index_html(const Rubric& rubric, const std::vector<StudentGrade>& grades);

}  // namespace glc
