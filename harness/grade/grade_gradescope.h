// A student's results.json in Gradescope's autograder format ("Autograder Specifications":
// https://gradescope-autograders.readthedocs.io/en/latest/specs/): the total `score`, the
// `execution_time` in seconds, the `output` shown above the tests (the score, the status, the
// compiler's log once), `stdout_visibility` and `visibility`, and one test per rubric item with
// `name`, `number`, `score`, `max_score`, `status` ("passed" or "failed"), `output` and the
// item's `visibility`, and for a failing item the student may see whose image a typical
// mistake explains, `extra_data: {diagnosis: [mistake names]}`. The strings are grade_feedback.h's,
// so a hidden item shows its label only.
#pragma once

#include <string>

#include "harness/grade/grade_rubric.h"
#include "harness/grade/grade_student.h"

namespace glc {

std::string gradescope_results_json(const Rubric& rubric, const StudentGrade& grade);

}  // namespace glc
