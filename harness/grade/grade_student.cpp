#include "harness/grade/grade_student.h"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "harness/compare/heatmap.h"
#include "harness/grade/grade_text.h"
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
  std::string missing, refused;
  for (const std::string& name : {rubric.vertex_shader, rubric.fragment_shader}) {
    const SubmissionFile file = check_submission_file(s.folder, name);
    if (file.problem == SubmissionFile::Problem::missing)
      missing += (missing.empty() ? "" : " and ") + name;
    else if (file.problem == SubmissionFile::Problem::refused)
      refused += (refused.empty() ? "" : "; ") + file.message;
  }
  const std::string why = missing.empty() ? "" : "missing " + missing;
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

  void not_rendered(const RenderFailure& why) {
    rec_.actual.failure = why.message;
    rec_.status = record_status(why.kind);
    rec_.message = why.message;
  }

  void judge(const RenderResult& actual) {
    rec_.actual.renderer = actual.renderer;
    rec_.actual.version = actual.version;
    rec_.actual.seconds = actual.seconds;
    if (actual.failure) return not_rendered(*actual.failure);
    rec_.actual.image = save(*actual.image, "actual.png");
    const CompareResult result = compare(*expected_.image, *actual.image, item_.tolerance);
    if (result.verdict == Verdict::size_mismatch) {
      rec_.status = Status::fail;
      rec_.message = "size mismatch: the shaders drew " + std::to_string(actual.image->width) +
                     "x" + std::to_string(actual.image->height);
      return;
    }
    rec_.compared = true;
    rec_.stats = result.stats;
    rec_.status = result.verdict == Verdict::fail ? Status::fail : Status::pass;
    rec_.message = stats_text(result.stats, item_.tolerance);
    grade_.passed = rec_.status == Status::pass;
    grade_.max_difference = result.stats.max_difference;
    write_png((report_dir_ / images_ / "heat.png").string(), heatmap(*expected_.image, result));
    write_mask_png((report_dir_ / images_ / "mask.png").string(), result.width, result.height,
                   result.error_mask);
    rec_.heatmap = (images_ / "heat.png").generic_string();
    rec_.error_mask = (images_ / "mask.png").generic_string();
  }

  // The points lead the record's line, so the report shows them on every row.
  std::pair<ItemGrade, ComparisonRecord> finish() {
    grade_.points = grade_.passed ? item_.points : 0;
    rec_.message = points_text(grade_.points) + " of " + points_text(item_.points) + " points; " +
                   rec_.message;
    return {grade_, rec_};
  }

 private:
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

void set_status(StudentGrade& g, GradeStatus status, const std::string& note) {
  if (status >= g.status) return;
  g.status = status;
  g.note = note;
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
  if (!unusable.empty()) set_status(g, GradeStatus::missing, unusable);
  // A program that does not compile fails the same way on every case: compiled once.
  std::optional<RenderFailure> compile_failure;
  std::optional<ShaderPaths> shaders;
  if (unusable.empty()) shaders.emplace(rubric, submission);
  for (std::size_t i = 0; i < rubric.items.size(); ++i) {
    ItemJudge judge(rubric.items[i], expected[i], report_dir, label);
    if (!unusable.empty()) {
      judge.not_rendered({Kind::other, "not rendered: " + unusable});
    } else if (compile_failure) {
      judge.not_rendered(*compile_failure);
    } else {
      const RenderResult actual =
          render_isolated(rubric.items[i].loaded.path, shaders->backend(), isolation);
      if (actual.failure) {
        const Kind kind = actual.failure->kind;
        const std::string line = first_error_line(actual.failure->message);
        set_status(g, status_of(kind),
                   kind == Kind::compile_error ? line : rubric.items[i].loaded.name + ": " + line);
        if (kind == Kind::compile_error) compile_failure = actual.failure;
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
