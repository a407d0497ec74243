// A class graded against one rubric (docs/architecture.md: `glconform grade SUBMISSIONS --rubric R
// --out DIR [-j N]`): the submissions found, each item's expected image rendered once for everyone,
// students graded -j at a time, each student's report written as soon as they are graded.
#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "harness/grade/grade_rubric.h"
#include "harness/grade/grade_student.h"

namespace glc {

struct GradeOptions {
  std::string submissions{};
  std::string rubric{};
  std::string out_dir{};
  // Gradescope's layout: one submission folder (--submission) and the results file (--results).
  std::string submission{};
  std::string results{};
  std::string cases_root = "cases";
  int jobs = 1;
  std::optional<double> timeout_seconds{};  // overrides the rubric's
  std::string command{};                    // recorded in every staff report
  // --shard I/N: grade only the students in_shard (harness/text/shard.h) puts in shard I.
  int shard_index = 1;
  int shard_count = 1;
};

// One per sub-folder of `dir` (its name is the student id), sorted by id; hidden folders and
// the output folder, should it lie inside, are not submissions, nor are files and links to
// nothing. An entry that cannot be resolved (a symbolic link loop) is a submission whose
// `unreadable` says why. Throws std::invalid_argument when `dir` is not a readable folder or
// holds no submission.
std::vector<Submission> find_submissions(const std::string& dir, const std::string& out_dir);

// rubric.items[i]'s expected image, rendered once for the whole class. Throws
// std::runtime_error naming the item when one cannot be rendered: no student could pass it.
std::vector<RenderResult> render_expected(const Rubric& rubric);

// Grades every submission and writes, after emptying them, its folders OUT/students/<student>/
// (the student's report.html, Gradescope results.json and images) and OUT/staff/<student>/ (the
// suite's report.html and results.json) (grade_layout.h); one progress line per student on
// `progress`. Results are in submission order.
std::vector<StudentGrade> grade_class(const Rubric& rubric,
                                      const std::vector<RenderResult>& expected,
                                      const std::vector<Submission>& submissions,
                                      const GradeOptions& options, std::FILE* progress);

}  // namespace glc
