#include "harness/grade/grade_single.h"

#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "harness/grade/grade_gradescope.h"
#include "harness/grade/submission_files.h"
#include "harness/image/atomic_file.h"
#include "harness/isolation/child_process.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

bool holds_a_shader(const fs::path& folder, const Rubric& rubric) {
  for (const std::string& name : {rubric.vertex_shader, rubric.fragment_shader})
    if (check_submission_file(folder, name).problem != SubmissionFile::Problem::missing)
      return true;
  return false;
}

}  // namespace

Submission single_submission(const std::string& dir, const Rubric& rubric) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::invalid_argument(dir + ": no such submission folder");
  const fs::path folder = fs::path(dir).lexically_normal();
  std::string id = folder.filename().string();
  if (id.empty() || id == "." || id == "..") id = fs::weakly_canonical(folder, ec).filename();
  if (id.empty()) id = "submission";
  if (holds_a_shader(folder, rubric)) return {id, folder};
  std::vector<fs::path> inner;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code entry_ec;
    if (!it->path().filename().string().starts_with(".") && it->is_directory(entry_ec))
      inner.push_back(it->path());
  }
  if (inner.size() == 1 && holds_a_shader(inner.front(), rubric)) return {id, inner.front()};
  return {id, folder};
}

StudentGrade grade_single(const Rubric& rubric, const std::vector<RenderResult>& expected,
                          const Submission& submission, const std::string& results_path,
                          const IsolationOptions& isolation) {
  const TempDir images("glconform-grade-images");
  if (images.path().empty()) throw std::runtime_error("cannot make a temporary folder for images");
  const auto start = std::chrono::steady_clock::now();
  StudentGrade g;
  try {
    g = grade_student(rubric, expected, submission, images.path(), isolation);
  } catch (const std::exception& e) {  // the grader's failure, on the student's result
    g.student = submission.student;
    g.status = GradeStatus::error;
    g.note = g.note_detail = std::string("the grader failed: ") + e.what();
    g.max_points = rubric.max_points();
    g.items.resize(rubric.items.size());
  }
  g.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_file_atomically(results_path, gradescope_results_json(rubric, g));
  return g;
}

}  // namespace glc
