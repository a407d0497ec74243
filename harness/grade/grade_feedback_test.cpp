// What a student reads: a hidden item is a label and nothing else, its name only where the
// rubric lets it show; a visible item shows its points and line.
#include "harness/grade/grade_feedback.h"

#include <catch2/catch.hpp>

namespace {

glc::Rubric two_items() {
  glc::Rubric rubric;
  rubric.title = "HW";
  for (const char* name : {"basics/specular_32", "shading/coarse_phong"}) {
    glc::RubricItem item;
    item.name = name;
    item.points = 2;
    rubric.items.push_back(item);
  }
  rubric.items[1].visibility = glc::Visibility::hidden;
  return rubric;
}

}  // namespace

TEST_CASE("a hidden item reads as its label only, its name where show_hidden_names allows") {
  glc::Rubric rubric = two_items();
  glc::StudentGrade grade;
  grade.max_points = 4;
  grade.points = 2;
  grade.items.resize(2);
  grade.items[0] = {true, 2, 0, glc::Status::pass, "max difference 0 LSB", {}, {}};
  grade.items[1] = {false, 0, 41, glc::Status::fail, "max difference 41 LSB at (3, 4)", {}, {}};
  CHECK(glc::item_label(rubric, 0) == "basics/specular_32");
  CHECK(glc::item_label(rubric, 1) == "hidden item 2");
  CHECK(glc::item_text(rubric, grade, 0) == "2 of 2 points; max difference 0 LSB");
  CHECK(glc::item_text(rubric, grade, 1) == "hidden item: its result is not shown");
  rubric.show_hidden_names = true;
  CHECK(glc::item_label(rubric, 1) == "shading/coarse_phong");
  CHECK(glc::score_text(rubric, grade) == "HW: 2 of 4 points (50.0%)");
}

TEST_CASE("the four visibilities are Gradescope's names, and no other is one") {
  for (const std::string& name : glc::visibility_names())
    CHECK(glc::visibility_name(*glc::parse_visibility(name)) == name);
  CHECK(glc::visibility_names() ==
        std::vector<std::string>{"visible", "hidden", "after_due_date", "after_published"});
  CHECK(!glc::parse_visibility("Hidden"));
}
