#include "harness/grade/grade_class.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "harness/grade/grade_layout.h"
#include "harness/grade/grade_student_view.h"
#include "harness/grade/grade_text.h"
#include "harness/grade/submission_files.h"
#include "harness/isolation/job_slots.h"
#include "harness/isolation/render_case.h"
#include "harness/report/report_files.h"
#include "harness/text/utc_time.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

bool is_not_found(const std::error_code& ec) {
  return ec == std::errc::no_such_file_or_directory || ec == std::errc::not_a_directory;
}

std::invalid_argument unreadable_submissions(const std::string& dir, const std::error_code& ec) {
  return std::invalid_argument(dir + ": " + path_error_text(ec) +
                               ", expected a readable folder of submissions");
}

bool same_folder(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

// The staff's view of the student: the suite's report of every item, hidden ones included.
void write_staff_report(const StudentGrade& g, const Rubric& rubric, const GradeOptions& options,
                        const std::string& started, double seconds) {
  RunReport report;
  report.out_dir = staff_folder(options.out_dir, g.student).string();
  report.headline = rubric.title + ", student " + g.student + ": " + points_text(g.points) +
                    " of " + points_text(g.max_points) + " points (" + percent_text(g.percent()) +
                    "%), " + grade_status_name(g.status);
  report.command = options.command + "  # " + report.headline;
  report.started_utc = started;
  report.complete = true;
  report.cases_total = report.cases_done = static_cast<int>(g.records.size());
  report.elapsed_seconds = seconds;
  report.records = g.records;
  write_reports(report, "");
}

// A regraded student's folders hold this grade's files only: an image of an item since removed
// or made hidden must not stay in the folder a student is given.
void clear_student_folders(const std::string& out_dir, const std::string& student) {
  if (!is_student_id(student)) return;
  std::error_code ec;
  fs::remove_all(student_folder(out_dir, student), ec);
  fs::remove_all(staff_folder(out_dir, student), ec);
}

// A file the grader cannot write is the grader's failure, shown on that student's row.
StudentGrade grade_or_error(const Rubric& rubric, const std::vector<RenderResult>& expected,
                            const Submission& submission, const std::string& out_dir,
                            const IsolationOptions& isolation) {
  try {
    return grade_student(rubric, expected, submission, staff_folder(out_dir, submission.student),
                         isolation);
  } catch (const std::exception& e) {
    StudentGrade g;
    g.student = submission.student;
    g.status = GradeStatus::error;
    g.note = e.what();
    g.max_points = rubric.max_points();
    g.items.resize(rubric.items.size());
    return g;
  }
}

}  // namespace

std::vector<Submission> find_submissions(const std::string& dir, const std::string& out_dir) {
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (ec && !is_not_found(ec)) throw unreadable_submissions(dir, ec);
  if (!fs::is_directory(status))
    throw std::invalid_argument(dir + ": no such folder of submissions");
  fs::directory_iterator it(dir, ec);
  if (ec) throw unreadable_submissions(dir, ec);
  std::vector<Submission> found;
  for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const fs::path path = it->path();
    const std::string name = path.filename().string();
    if (name.starts_with(".")) continue;
    std::error_code entry_ec;
    const fs::file_status entry = it->status(entry_ec);
    // A link to nothing is skipped like a file; one that cannot be resolved (a loop) may be
    // meant as a student's folder, so that student is listed with the reason.
    if (entry_ec && !is_not_found(entry_ec)) {
      found.push_back(
          {name, path, path.string() + ": " + path_error_text(entry_ec) + ", expected a folder"});
    } else if (fs::is_directory(entry) && !same_folder(path, out_dir)) {
      found.push_back({name, path});
    }
  }
  if (ec) throw unreadable_submissions(dir, ec);
  if (found.empty())
    throw std::invalid_argument(dir + " holds no submission (one sub-folder per student)");
  std::sort(found.begin(), found.end(),
            [](const Submission& a, const Submission& b) { return a.student < b.student; });
  return found;
}

std::vector<RenderResult> render_expected(const Rubric& rubric) {
  std::vector<RenderResult> images;
  for (const RubricItem& item : rubric.items) {
    RenderResult r = render_variant(item.loaded, RenderVariant{item.expected, false});
    if (!r.image)
      throw std::runtime_error(
          "the expected image of " + item.loaded.name + " (" + item.expected +
          ") cannot be rendered: " + (r.failure ? r.failure->message : "no image"));
    images.push_back(std::move(r));
  }
  return images;
}

std::vector<StudentGrade> grade_class(const Rubric& rubric,
                                      const std::vector<RenderResult>& expected,
                                      const std::vector<Submission>& submissions,
                                      const GradeOptions& options, std::FILE* progress) {
  IsolationOptions isolation;
  isolation.timeout_seconds = options.timeout_seconds.value_or(rubric.timeout_seconds);
  std::vector<StudentGrade> grades(submissions.size());
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  int done = 0;
  // `jobs` students at a time; a hanging render steps out of its slot into the background
  // (job_slots.h), so more threads than slots are kept.
  JobSlots slots(std::max(1, options.jobs));
  auto worker = [&] {
    for (;;) {
      const JobSlots::Seat seat(slots);
      const std::size_t i = next++;
      if (i >= submissions.size()) break;
      const std::string started = utc_now();
      const auto start = std::chrono::steady_clock::now();
      clear_student_folders(options.out_dir, submissions[i].student);
      StudentGrade g = grade_or_error(rubric, expected, submissions[i], options.out_dir, isolation);
      g.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      try {
        write_staff_report(g, rubric, options, started, g.seconds);
        write_student_folder(rubric, g, staff_folder(options.out_dir, g.student),
                             student_folder(options.out_dir, g.student));
      } catch (const std::exception& e) {
        g.status = GradeStatus::error;
        g.note = std::string("report not written: ") + e.what();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      std::fprintf(progress, "[%d/%zu] %s: %s of %s points (%s%%), %s%s%s\n", ++done,
                   submissions.size(), g.student.c_str(), points_text(g.points).c_str(),
                   points_text(g.max_points).c_str(), percent_text(g.percent()).c_str(),
                   grade_status_name(g.status), g.note.empty() ? "" : ": ", g.note.c_str());
      grades[i] = std::move(g);
    }
  };
  const int threads = std::max(
      1, std::min<int>(options.jobs + kBackgroundRenders, static_cast<int>(submissions.size())));
  std::vector<std::jthread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  pool.clear();  // joins
  return grades;
}

}  // namespace glc
