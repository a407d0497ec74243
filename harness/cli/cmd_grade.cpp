// glconform grade: check everything first (options, rubric, its cases, the submissions folder,
// the expected images), so bad input exits 2 with nothing written; then grade the class, write
// DIR/class.csv and DIR/index.html (earlier rows of students not graded now kept, stale
// folders removed: grade_merge.h), and print the class summary. With --submission, grade one
// folder into a Gradescope results.json. Exit 0 once graded, whatever the students scored.
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "harness/cli/bad_input.h"
#include "harness/cli/cli.h"
#include "harness/cli/grade_options.h"
#include "harness/grade/grade_class_files.h"
#include "harness/grade/grade_merge.h"
#include "harness/grade/grade_single.h"
#include "harness/grade/grade_summary.h"
#include "harness/grade/grade_text.h"
#include "harness/text/shard.h"

namespace glc {
namespace {

// The students `--shard I/N` grades (in_shard of their id); all of them without --shard.
std::vector<Submission> shard_of(std::vector<Submission> all, const GradeOptions& options) {
  if (options.shard_count == 1) return all;
  std::vector<Submission> mine;
  for (Submission& s : all)
    if (in_shard(s.student, options.shard_index, options.shard_count)) mine.push_back(std::move(s));
  return mine;  // may be empty: a CI matrix can have more shards than students
}

int grade_one(const GradeOptions& options, const Rubric& rubric, const Submission& submission,
              const std::vector<RenderResult>& expected) {
  IsolationOptions isolation;
  isolation.timeout_seconds = options.timeout_seconds.value_or(rubric.timeout_seconds);
  try {
    const StudentGrade g = grade_single(rubric, expected, submission, options.results, isolation);
    std::printf("%s: %s of %s points (%s%%), %s%s%s\nresults: %s\n", g.student.c_str(),
                points_text(g.points).c_str(), points_text(g.max_points).c_str(),
                percent_text(g.percent()).c_str(), grade_status_name(g.status),
                g.note.empty() ? "" : ": ", g.note.c_str(),
                std::filesystem::absolute(options.results).string().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glconform grade: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace

int cmd_grade(const Args& args) {
  GradeOptions options;
  Rubric rubric;
  std::vector<Submission> submissions;
  if (const auto exit = bad_input_exit("grade", kGradeUsage, [&] {
        options = parse_grade_options(args);
        rubric = load_rubric(options.rubric, options.cases_root);
        if (options.submission.empty())
          submissions = shard_of(find_submissions(options.submissions, options.out_dir), options);
        else
          submissions = {single_submission(options.submission, rubric)};
      }))
    return *exit;
  for (const RubricItem& item : rubric.items) print_warnings(item.loaded.warnings);
  std::vector<RenderResult> expected;
  try {
    expected = render_expected(rubric);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glconform grade: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "%s: %zu items, %s points, %zu submissions\n", rubric.title.c_str(),
               rubric.items.size(), points_text(rubric.max_points()).c_str(), submissions.size());
  if (!options.submission.empty()) return grade_one(options, rubric, submissions.front(), expected);
  const MergedClass merged = merge_with_earlier(
      rubric, options.out_dir, grade_class(rubric, expected, submissions, options, stderr));
  const std::filesystem::path out(options.out_dir);
  try {
    write_class_files(rubric, options.out_dir, merged.grades,
                      ClassShard{options.shard_index, options.shard_count});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glconform grade: %s\n", e.what());
    return 1;
  }
  for (const std::string& id : remove_stale_folders(options.out_dir, merged.grades))
    std::fprintf(stderr, "removed the folders of %s: no row of class.csv lists them\n", id.c_str());
  if (merged.kept > 0 || merged.dropped > 0)
    std::fprintf(stderr, "class.csv: %d earlier rows kept, %d dropped\n", merged.kept,
                 merged.dropped);
  std::printf("%s\nclass: %s\nindex: %s\n", summary_text(summarize(merged.grades)).c_str(),
              std::filesystem::absolute(out / "class.csv").string().c_str(),
              std::filesystem::absolute(out / "index.html").string().c_str());
  return 0;
}

}  // namespace glc
