// What a student reads about their grade, in one wording for the student's report and the
// Gradescope results.json: an item's label, its line, the status. Nothing here names a folder
// of the grader's machine, the command line or a case file, and a hidden item
// (grade_visibility.h) gets a label and nothing else.
#pragma once

#include <cstddef>
#include <string>

#include "harness/grade/grade_rubric.h"
#include "harness/grade/grade_student.h"

namespace glc {

// "basics/specular_32" (the item's name), or "hidden item 3" for a hidden item whose name the
// rubric keeps back.
std::string item_label(const Rubric& rubric, std::size_t item);

// "2 of 3 points; max difference 41 LSB at ..." for an item the student may see; "hidden item:
// its result is not shown" for a hidden one. A diagnosis's feedback is shown after it.
std::string item_text(const Rubric& rubric, const StudentGrade& grade, std::size_t item);

// "Assignment 3: 7 of 10 points (70.0%)".
std::string score_text(const Rubric& rubric, const StudentGrade& grade);

// Why the status is not graded, in a student's words ("compile_error: phong.frag: 0:12(3):
// error: ...", "timeout: hidden item 3: no result after 10 s"); "" when graded.
std::string status_text(const Rubric& rubric, const StudentGrade& grade);

}  // namespace glc
