#include "harness/grade/grade_summary.h"

#include "harness/grade/grade_text.h"

namespace glc {

ClassSummary summarize(const std::vector<StudentGrade>& grades) {
  ClassSummary s;
  s.students = static_cast<int>(grades.size());
  for (const StudentGrade& g : grades) {
    s.mean_points += g.points;
    s.mean_percent += g.percent();
    s.max_points = g.max_points;
    ++s.by_status[g.status];
  }
  if (s.students > 0) {
    s.mean_points /= s.students;
    s.mean_percent /= s.students;
  }
  return s;
}

std::string summary_text(const ClassSummary& s) {
  std::string text = std::to_string(s.students) + (s.students == 1 ? " student" : " students") +
                     ", mean " + points_text(s.mean_points) + " of " + points_text(s.max_points) +
                     " points (" + percent_text(s.mean_percent) + "%)";
  const auto count = [&](GradeStatus status) {
    const auto it = s.by_status.find(status);
    return it == s.by_status.end() ? 0 : it->second;
  };
  text += "; compile errors: " + std::to_string(count(GradeStatus::compile_error)) +
          ", missing files: " + std::to_string(count(GradeStatus::missing)) +
          ", timeouts: " + std::to_string(count(GradeStatus::timeout));
  for (const GradeStatus other : {GradeStatus::crash, GradeStatus::error})
    if (count(other) > 0)
      text += ", " + std::string(grade_status_name(other)) + ": " + std::to_string(count(other));
  return text;
}

}  // namespace glc
