// The rubric of `glconform grade` (examples/grading/README.md): the assignment's title, the
// shader file names every submission holds, and the graded items, each a case rendered by the
// expected backend and by the student's shaders, compared under a tolerance, worth some points.
#pragma once

#include <string>
#include <vector>

#include "harness/case/load_case.h"
#include "harness/compare/compare.h"
#include "harness/grade/grade_credit.h"
#include "harness/grade/grade_visibility.h"

namespace glc {

// One graded case. A folder item becomes one RubricItem per case, its points split equally.
struct RubricItem {
  LoadedCase loaded{};
  std::string expected{};  // backend name (backend.h)
  Tolerance tolerance{};
  double points = 0;
  // What students see it called: the item's `name` (with " 1/3", ... for a folder's cases),
  // else the case's name.
  std::string name{};
  Visibility visibility{Visibility::visible};
  Credit credit{};                    // how the points are earned (grade_credit.h)
  std::vector<std::string> accept{};  // accepted variants' names, in the rubric's order
};

struct Rubric {
  std::string path;
  std::string title;
  std::string vertex_shader;  // file names inside each submission folder
  std::string fragment_shader;
  double timeout_seconds = 10;  // per render of a student's shaders
  // Whether a hidden item's name shows in a student's files (else "hidden item N").
  bool show_hidden_names{false};
  std::vector<RubricItem> items{};

  double max_points() const;
};

// Loads and checks the rubric and every case it names; the first problem is thrown as a
// CaseError (FILE:LINE:COL: message), in the rubric or in the case file. A relative case or
// folder path is looked up beside the rubric, then under the rubric's `cases_root` (relative to
// the rubric's folder), then under cases_root, so a rubric grades the same from any directory.
Rubric load_rubric(const std::string& path, const std::string& cases_root = "cases");

}  // namespace glc
