#include "harness/grade/grade_feedback.h"

#include "harness/grade/grade_text.h"

namespace glc {

std::string item_label(const Rubric& rubric, std::size_t item) {
  const RubricItem& i = rubric.items[item];
  if (shows_details(i.visibility) || rubric.show_hidden_names) return i.name;
  return "hidden item " + std::to_string(item + 1);
}

std::string item_text(const Rubric& rubric, const StudentGrade& grade, std::size_t item) {
  if (!shows_details(rubric.items[item].visibility)) return "hidden item: its result is not shown";
  const ItemGrade& g = grade.items[item];
  std::string text = points_text(g.points) + " of " + points_text(rubric.items[item].points) +
                     " points; " + (g.detail.empty() ? "not graded" : g.detail);
  return text;
}

std::string score_text(const Rubric& rubric, const StudentGrade& grade) {
  return rubric.title + ": " + points_text(grade.points) + " of " + points_text(grade.max_points) +
         " points (" + percent_text(grade.percent()) + "%)";
}

std::string status_text(const Rubric& rubric, const StudentGrade& grade) {
  if (grade.status == GradeStatus::graded) return "";
  std::string text = std::string(grade_status_name(grade.status)) + ": ";
  if (grade.note_item >= 0)
    text += item_label(rubric, static_cast<std::size_t>(grade.note_item)) + ": ";
  return text + grade.note_detail;
}

}  // namespace glc
