// One submission in Gradescope's layout (`glconform grade --submission DIR --rubric R
// --results FILE`): Gradescope puts the student's files straight in /autograder/submission and
// reads /autograder/results/results.json. The folder holds the rubric's shader files itself,
// or (a student who uploaded a folder) one sub-folder that does.
#pragma once

#include <string>
#include <vector>

#include "harness/grade/grade_rubric.h"
#include "harness/grade/grade_student.h"

namespace glc {

// The submission in `dir`: `dir` itself, or its one visible sub-folder when `dir` holds neither
// shader and that sub-folder holds one. Throws std::invalid_argument when `dir` is not a
// folder.
Submission single_submission(const std::string& dir, const Rubric& rubric);

// Grades the submission (its images in a temporary folder, removed afterwards) and writes
// `results_path` in Gradescope's format (grade_gradescope.h) atomically. Throws
// std::runtime_error when the file cannot be written.
StudentGrade grade_single(const Rubric& rubric, const std::vector<RenderResult>& expected,
                          const Submission& submission, const std::string& results_path,
                          const IsolationOptions& isolation);

}  // namespace glc
