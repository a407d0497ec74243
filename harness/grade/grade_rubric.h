// The rubric of `glconform grade` (examples/grading/README.md): the assignment's title, the
// shader file names every submission holds, and the graded items, each a case rendered by the
// expected backend and by the student's shaders, compared under a tolerance, worth some points.
#pragma once

#include <string>
#include <vector>

#include "harness/case/load_case.h"
#include "harness/compare/compare.h"

namespace glc {

// One graded case. A folder item becomes one RubricItem per case, its points split equally.
struct RubricItem {
  LoadedCase loaded;
  std::string expected;  // backend name (backend.h)
  Tolerance tolerance;
  double points = 0;
};

struct Rubric {
  std::string path;
  std::string title;
  std::string vertex_shader;  // file names inside each submission folder
  std::string fragment_shader;
  double timeout_seconds = 10;  // per render of a student's shaders
  std::vector<RubricItem> items;

  double max_points() const;
};

// Loads and checks the rubric and every case it names; the first problem is thrown as a
// CaseError (FILE:LINE:COL: message), in the rubric or in the case file. A relative case or
// folder path is looked up beside the rubric, then under cases_root.
Rubric load_rubric(const std::string& path, const std::string& cases_root = "cases");

}  // namespace glc
