// The folder a student is given, DIR/students/<id>/ (grade_layout.h): report.html, readable
// anywhere (its images beside it, every link relative and inside the folder; no command line,
// no path of the grader's machine, no case file), results.json in Gradescope's format
// (grade_gradescope.h), and images/item<N>/{reference,yours,difference}.png for each item the
// student may see. A hidden item has no image here and its row shows its label only.
#pragma once

#include <filesystem>

#include "harness/grade/grade_rubric.h"
#include "harness/grade/grade_student.h"

namespace glc {

// The student's report.html: the score and status, the compiler's log once, then per item
// its label, points and line, and Reference | Yours | Difference where the student may see
// them and images exist.
std::string student_report_html(const Rubric& rubric, const StudentGrade& grade);

// Writes the folder from the grade and the staff's images under `staff_dir` (the folder
// grade_student wrote them to). Every file through write_file_atomically; throws
// std::runtime_error naming the file that could not be written.
void write_student_folder(const Rubric& rubric, const StudentGrade& grade,
                          const std::filesystem::path& staff_dir,
                          const std::filesystem::path& student_dir);

}  // namespace glc
