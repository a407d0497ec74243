// Grades one submission against a rubric: each item's case rendered with the student's shaders
// (glsl:VERT,FRAG in a child process, with the rubric's timeout), compared with the item's
// expected image, points for a pass, and a failing image's diagnosis (diagnosis.h). Writes the
// images under the staff's folder of the student and returns records shaped like `glconform
// run`'s, so the suite's report writers show them; grade_student_view.h makes the student's
// folder from the grade.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "harness/backends/backend.h"
#include "harness/grade/grade_rubric.h"
#include "harness/isolation/isolated_render.h"
#include "harness/report/record.h"

namespace glc {

// The student's status in class.csv, worst first when several apply: a missing shader (or one
// the grader may not read: a link loop, a link out of the submission folder), then a compile (or
// link) error, a timeout, a crash, a failure of the grader itself, else graded.
enum class GradeStatus { missing, compile_error, timeout, crash, error, graded };

const char* grade_status_name(GradeStatus status);  // "compile_error", ...

struct Submission {
  std::string student;  // the folder's name
  std::filesystem::path folder;
  // Why the folder cannot be read ("PATH: symbolic link loop, expected a folder"); empty when
  // it can. Such a student is graded `missing` with this as the note.
  std::string unreadable{};
};

struct ItemGrade {
  bool passed = false;  // the comparer's verdict: pass, or differences all excused on edges
  double points = 0;
  int max_difference = -1;  // LSB; -1 when no image was compared
  Status status{Status::fail};
  // What happened, in a student's words and without the points or any path: the statistics, or
  // "the shaders do not compile (the log is at the top)", "not run: an earlier item timed out".
  std::string detail{};
  // A failing item's typical mistakes (names) and the one feedback sentence for the student,
  // from harness/grade/diagnosis.h; empty where nothing was diagnosed.
  std::vector<std::string> diagnosis{};
  std::string feedback{};
  double share = 0;        // of the item's points, by the rubric's credit rule (grade_credit.h)
  std::string accepted{};  // the accepted variant the image matched, when not the reference
};

struct StudentGrade {
  std::string student{};
  GradeStatus status = GradeStatus::graded;
  std::string note{};  // why the status is not graded, in one line, for staff
  // The note in a student's words: the item it concerns by its student-facing label, no path.
  int note_item = -1;         // the item the note is about, -1 for none
  std::string note_detail{};  // the note without the item's case name
  std::string compile_log{};  // the compiler's log, its file names without their folders
  double points = 0;
  double max_points = 0;
  double seconds = 0;              // grading this student took
  std::vector<ItemGrade> items{};  // in rubric order
  std::vector<ComparisonRecord> records{};

  double percent() const { return max_points > 0 ? 100 * points / max_points : 0; }
};

// expected[i] is rubric.items[i]'s expected render (with an image). Images go under report_dir;
// the records' paths are relative to it. After an item times out the rest are not rendered
// (status timeout, 0 points): a looping shader costs one time limit, not one per item.
StudentGrade grade_student(const Rubric& rubric, const std::vector<RenderResult>& expected,
                           const Submission& submission, const std::filesystem::path& report_dir,
                           const IsolationOptions& isolation);

}  // namespace glc
