#include "harness/grade/grade_student.h"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "harness/compare/heatmap.h"
#include "harness/grade/diagnosis.h"
#include "harness/grade/grade_credit.h"
#include "harness/grade/grade_text.h"
#include "harness/grade/reference_render.h"
#include "harness/grade/submission_files.h"
#include "harness/image/png_io.h"
#include "harness/isolation/child_process.h"
#include "harness/report/case_info.h"
#include "harness/report/stats_text.h"

namespace glc {
namespace {

namespace fs = std::filesystem;
using Kind = RenderFailure::Kind;

// Why the shaders cannot be rendered ("missing phong.frag", "phong.vert: symbolic link out of
// the submission folder, expected a file inside it"), or "" when both are files inside the
// student's folder. Nothing here reads a shader, so a refused one is never read.
std::string unusable_shaders(const Rubric& rubric, const Submission& s) {
  if (!s.unreadable.empty()) return s.unreadable;
  std::string missing, refused, slips;
  for (const std::string& name : {rubric.vertex_shader, rubric.fragment_shader}) {
    const SubmissionFile file = check_submission_file(s.folder, name);
    if (file.problem == SubmissionFile::Problem::missing) {
      missing += (missing.empty() ? "" : " and ") + name;
      const std::string slip = near_miss(s.folder, name);
      if (!slip.empty()) slips += "; found " + slip + "; the rubric asks for " + name;
    } else if (file.problem == SubmissionFile::Problem::refused)
      refused += (refused.empty() ? "" : "; ") + file.message;
  }
  const std::string why = missing.empty() ? "" : "missing " + missing + slips;
  return why + (why.empty() || refused.empty() ? "" : "; ") + refused;
}

GradeStatus status_of(Kind kind) {
  switch (kind) {
    case Kind::compile_error:
      return GradeStatus::compile_error;
    case Kind::timeout:
      return GradeStatus::timeout;
    case Kind::crash:
      return GradeStatus::crash;
    default:
      return GradeStatus::error;
  }
}

Status record_status(Kind kind) {
  switch (kind) {
    case Kind::timeout:
      return Status::timeout;
    case Kind::crash:
      return Status::crash;
    default:
      return Status::fail;
  }
}

// The line of a failure a teacher scans for: the first naming an error (after the compile log's
// "FILE: compile failed" heading, whose file name it keeps), else the first.
std::string first_error_line(const std::string& message) {
  const std::size_t first_end = std::min(message.find('\n'), message.size());
  const std::string first = message.substr(0, first_end);
  const std::string heading = ": compile failed";
  if (!first.ends_with(heading)) return first;
  const std::string file = fs::path(first.substr(0, first.size() - heading.size())).filename();
  for (std::size_t start = first_end + 1; start < message.size();) {
    const std::size_t end = std::min(message.find('\n', start), message.size());
    const std::string line = message.substr(start, end - start);
    if (line.find("error") != std::string::npos) return file + ": " + line;
    start = end + 1;
  }
  return first;
}

// What a student reads about an item the shaders drew nothing for.
std::string failure_detail(const RenderFailure& failure) {
  switch (failure.kind) {
    case Kind::compile_error:
      return "not rendered: the shaders do not compile (the compiler's log is at the top)";
    case Kind::timeout:
      return "timeout: " + first_error_line(failure.message);
    case Kind::crash:
      return "crash: the render's process died";
    default:
      return "not rendered: the grader could not render this item";
  }
}

// Everything an item's record holds before the student's render: the case, the expected side.
class ItemJudge {
 public:
  ItemJudge(const RubricItem& item, const RenderResult& expected, const fs::path& report_dir,
            const std::string& actual_label)
      : item_(item),
        expected_(expected),
        report_dir_(report_dir),
        images_(fs::path("images") / item.loaded.name) {
    rec_.case_info = case_info_of(item.loaded);
    rec_.tolerance = item.tolerance;
    rec_.expected = {item.expected, expected.renderer, expected.version, expected.seconds, {}, {}};
    rec_.actual.variant = actual_label;
    fs::create_directories(report_dir / images_);
    rec_.expected.image = save(*expected.image, "expected.png");
  }

  void not_rendered(const RenderFailure& why, const std::string& detail) {
    rec_.actual.failure = why.message;
    rec_.status = record_status(why.kind);
    rec_.message = why.message;
    grade_.detail = detail;
  }

  void judge(const RenderResult& actual) {
    rec_.actual.renderer = actual.renderer;
    rec_.actual.version = actual.version;
    rec_.actual.seconds = actual.seconds;
    if (actual.failure) return not_rendered(*actual.failure, failure_detail(*actual.failure));
    rec_.actual.image = save(*actual.image, "actual.png");
    const CompareResult result = compare(*expected_.image, *actual.image, item_.tolerance);
    if (result.verdict == Verdict::size_mismatch) {
      rec_.status = Status::fail;
      rec_.message = "size mismatch: the shaders drew " + std::to_string(actual.image->width) +
                     "x" + std::to_string(actual.image->height);
      grade_.detail = rec_.message;
      return;
    }
    rec_.compared = true;
    rec_.stats = result.stats;
    rec_.status = result.verdict == Verdict::fail ? Status::fail : Status::pass;
    rec_.message = stats_text(result.stats, item_.tolerance);
    grade_.passed = rec_.status == Status::pass;
    CompareStats credited = result.stats;
    if (!grade_.passed) judge_accepted(*actual.image, credited);
    grade_.detail = rec_.message;
    grade_.max_difference = credited.max_difference;
    grade_.share = credit_share(item_.credit, grade_.passed, credited);
    if (!grade_.passed) {
      const Diagnosis d = diagnose(item_.loaded, item_.expected, *actual.image, item_.tolerance);
      grade_.diagnosis = d.mistakes;
      grade_.feedback = d.feedback;
    }
    write_png((report_dir_ / images_ / "heat.png").string(), heatmap(*expected_.image, result));
    write_mask_png((report_dir_ / images_ / "mask.png").string(), result.width, result.height,
                   result.error_mask);
    rec_.heatmap = (images_ / "heat.png").generic_string();
    rec_.error_mask = (images_ / "mask.png").generic_string();
  }

  // The points lead the record's line, so the report shows them on every row.
  std::pair<ItemGrade, ComparisonRecord> finish() {
    grade_.points = item_.points * grade_.share;
    grade_.status = rec_.status;
    rec_.message = points_text(grade_.points) + " of " + points_text(item_.points) + " points; " +
                   rec_.message;
    std::string mistakes;
    for (const std::string& m : grade_.diagnosis) mistakes += (mistakes.empty() ? "" : ", ") + m;
    if (!mistakes.empty()) rec_.message += "; diagnosis: " + mistakes + ": " + grade_.feedback;
    return {grade_, rec_};
  }

 private:
  // The rubric's accepted readings (grade_credit.h), each compared under the item's own
  // tolerance: the first that matches passes the item, and the closest one (fewest failing
  // pixels) is what partial credit is computed from.
  void judge_accepted(const Image& actual, CompareStats& credited) {
    for (const std::string& name : item_.accept) {
      const AcceptedVariant* v = find_accepted_variant(name);
      if (!v) continue;
      Scene scene = item_.loaded.scene;
      v->change_scene(scene);
      const std::optional<Image> image = render_reference_in_process(scene, item_.expected);
      if (!image) continue;
      const CompareResult r = compare(*image, actual, item_.tolerance);
      if (r.verdict == Verdict::size_mismatch) continue;
      if (r.verdict != Verdict::fail) {
        grade_.passed = true;
        grade_.accepted = name;
        rec_.status = Status::pass;
        rec_.message = "matches the reference with " + std::string(v->meaning) +
                       ", which the rubric accepts (" + name +
                       "): " + stats_text(r.stats, item_.tolerance);
        credited = r.stats;
        return;
      }
      if (r.stats.failing < credited.failing) credited = r.stats;
    }
  }

  std::string save(const Image& image, const char* file) const {
    write_png((report_dir_ / images_ / file).string(), image);
    return (images_ / file).generic_string();
  }

  const RubricItem& item_;
  const RenderResult& expected_;
  fs::path report_dir_;
  fs::path images_;
  ComparisonRecord rec_;
  ItemGrade grade_;
};

// The student's shaders at paths a backend name can carry: glsl:VERT,FRAG has exactly one comma
// (scene/backend_names.h), so paths holding one (a folder named "Smith, Jo") are copied first,
// under the rubric's file names, to a private folder removed afterwards.
class ShaderPaths {
 public:
  ShaderPaths(const Rubric& rubric, const Submission& s)
      : vertex_((s.folder / rubric.vertex_shader).string()),
        fragment_((s.folder / rubric.fragment_shader).string()) {
    if (vertex_.find(',') == std::string::npos && fragment_.find(',') == std::string::npos) return;
    copy_.emplace("glconform-grade");
    if (copy_->path().empty())
      throw std::runtime_error("cannot make a temporary folder for " + s.student + "'s shaders");
    vertex_ = copy_into(vertex_, rubric.vertex_shader);
    fragment_ = copy_into(fragment_, rubric.fragment_shader);
  }
  ShaderPaths(const ShaderPaths&) = delete;
  ShaderPaths& operator=(const ShaderPaths&) = delete;

  std::string backend() const { return user_shader_name({vertex_, fragment_}); }

 private:
  std::string copy_into(const std::string& from, const std::string& name) const {
    const fs::path to = fs::path(copy_->path()) / fs::path(name).filename();
    fs::copy_file(from, to);
    return to.string();
  }

  std::string vertex_;
  std::string fragment_;
  std::optional<TempDir> copy_;  // the private folder, when the shaders were copied
};

void set_status(StudentGrade& g, GradeStatus status, const std::string& note, int item = -1,
                const std::string& detail = "") {
  if (status >= g.status) return;
  g.status = status;
  g.note = note;
  g.note_item = item;
  g.note_detail = detail.empty() ? note : detail;
}

// The compiler's log with each "PATH: compile failed" heading reduced to the file's name, so no
// folder of the grader's machine reaches a student.
std::string without_folders(const std::string& log) {
  const std::string heading = ": compile failed";
  std::string out;
  for (std::size_t start = 0; start < log.size();) {
    const std::size_t end = std::min(log.find('\n', start), log.size());
    std::string line = log.substr(start, end - start);
    if (line.ends_with(heading))
      line = fs::path(line.substr(0, line.size() - heading.size())).filename().string() + heading;
    out += line + (end < log.size() ? "\n" : "");
    start = end + 1;
  }
  return out;
}

}  // namespace

const char* grade_status_name(GradeStatus status) {
  switch (status) {
    case GradeStatus::missing:
      return "missing";
    case GradeStatus::compile_error:
      return "compile_error";
    case GradeStatus::timeout:
      return "timeout";
    case GradeStatus::crash:
      return "crash";
    case GradeStatus::error:
      return "error";
    case GradeStatus::graded:
      return "graded";
  }
  return "error";
}

StudentGrade grade_student(const Rubric& rubric, const std::vector<RenderResult>& expected,
                           const Submission& submission, const fs::path& report_dir,
                           const IsolationOptions& isolation) {
  StudentGrade g;
  g.student = submission.student;
  g.max_points = rubric.max_points();
  const std::string label = user_shader_name({rubric.vertex_shader, rubric.fragment_shader});
  const std::string unusable = unusable_shaders(rubric, submission);
  // A student's files name no folder of the grader's machine.
  const std::string unusable_for_student =
      submission.unreadable.empty() ? unusable : "the submission folder cannot be read";
  if (!unusable.empty()) set_status(g, GradeStatus::missing, unusable, -1, unusable_for_student);
  // A program that does not compile fails the same way on every case: compiled once.
  std::optional<RenderFailure> compile_failure;
  // A shader that ran past the limit once is likely to again: the rest is not rendered.
  bool timed_out = false;
  std::optional<ShaderPaths> shaders;
  if (unusable.empty()) shaders.emplace(rubric, submission);
  for (std::size_t i = 0; i < rubric.items.size(); ++i) {
    ItemJudge judge(rubric.items[i], expected[i], report_dir, label);
    if (!unusable.empty()) {
      judge.not_rendered({Kind::other, "not rendered: " + unusable},
                         "not rendered: " + unusable_for_student);
    } else if (compile_failure) {
      judge.not_rendered(*compile_failure, failure_detail(*compile_failure));
    } else if (timed_out) {
      const std::string why = "not run: an earlier item timed out";
      judge.not_rendered({Kind::timeout, why}, why);
    } else {
      const RenderResult actual =
          render_isolated(rubric.items[i].loaded.path, shaders->backend(), isolation);
      if (actual.failure) {
        const Kind kind = actual.failure->kind;
        const std::string line = first_error_line(actual.failure->message);
        if (kind == Kind::compile_error)
          set_status(g, status_of(kind), line);
        else
          set_status(g, status_of(kind), rubric.items[i].loaded.name + ": " + line,
                     static_cast<int>(i), line);
        if (kind == Kind::compile_error) {
          compile_failure = actual.failure;
          g.compile_log = without_folders(actual.failure->message);
        }
        if (kind == Kind::timeout) timed_out = true;
      }
      judge.judge(actual);
    }
    auto [item, record] = judge.finish();
    g.points += item.points;
    g.items.push_back(item);
    g.records.push_back(std::move(record));
  }
  return g;
}

}  // namespace glc
