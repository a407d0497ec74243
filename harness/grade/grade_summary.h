// The class at a glance, as the terminal and index.html show it: how many students, the mean
// score, and how many of each status.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "harness/grade/grade_student.h"

namespace glc {

struct ClassSummary {
  int students = 0;
  double mean_points = 0;
  double max_points = 0;
  double mean_percent = 0;
  std::map<GradeStatus, int> by_status;  // only the statuses that occur
};

ClassSummary summarize(const std::vector<StudentGrade>& grades);

// "4 students, mean 5.5 of 10 points (55.0%); 1 graded fully, 2 graded, 1 compile_error, ..."
std::string summary_text(const ClassSummary& summary);

}  // namespace glc
