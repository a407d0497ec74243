// glconform grade: check everything first (options, rubric, its cases, the submissions folder,
// the expected images), so bad input exits 2 with nothing written; then grade the class, write
// DIR/class.csv and DIR/index.html, and print the class summary. Exit 0 once the class is
// graded, whatever the students scored.
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "harness/cli/bad_input.h"
#include "harness/cli/cli.h"
#include "harness/cli/grade_options.h"
#include "harness/grade/grade_csv.h"
#include "harness/grade/grade_index.h"
#include "harness/grade/grade_summary.h"
#include "harness/grade/grade_text.h"
#include "harness/report/atomic_file.h"

namespace glc {

int cmd_grade(const Args& args) {
  GradeOptions options;
  Rubric rubric;
  std::vector<Submission> submissions;
  if (const auto exit = bad_input_exit("grade", kGradeUsage, [&] {
        options = parse_grade_options(args);
        rubric = load_rubric(options.rubric, options.cases_root);
        submissions = find_submissions(options.submissions, options.out_dir);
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
  const std::vector<StudentGrade> grades =
      grade_class(rubric, expected, submissions, options, stderr);
  const std::filesystem::path out(options.out_dir);
  try {
    write_file_atomically((out / "class.csv").string(), class_csv(rubric, grades));
    write_file_atomically((out / "index.html").string(), class_index_html(rubric, grades));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glconform grade: %s\n", e.what());
    return 1;
  }
  std::printf("%s\nclass: %s\nindex: %s\n", summary_text(summarize(grades)).c_str(),
              std::filesystem::absolute(out / "class.csv").string().c_str(),
              std::filesystem::absolute(out / "index.html").string().c_str());
  return 0;
}

}  // namespace glc
