// glconform merge: read every shard's results.json and check the set (a bad one exits 2 before
// anything is written), then write the merged report as one run would have, print the summary
// table and where the report is. Exit 0 / 1 / 2 / 4 as docs/architecture.md "merge" says.
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "harness/cli/bad_input.h"
#include "harness/cli/cli.h"
#include "harness/cli/option_tokens.h"
#include "harness/grade/grade_rubric.h"
#include "harness/grade/grade_shards.h"
#include "harness/grade/grade_summary.h"
#include "harness/report/summary.h"
#include "harness/suite/merge_shards.h"

namespace glc {
namespace {

constexpr const char* kUsage =
    "usage: glconform merge DIR... --out DIR [--junit FILE] [--allow-incomplete]\n"
    "       glconform merge CLASS_DIR... --rubric RUBRIC.yaml --out DIR [--cases-root DIR]";

// A set of class folders (`glconform grade --shard I/N`) needs the rubric their columns follow.
struct ClassMergeOptions {
  std::string rubric{};
  std::string cases_root = "cases";
};

MergeOptions parse_merge_options(const Args& args, ClassMergeOptions& class_options) {
  MergeOptions o;
  o.command = "glconform merge";
  for (const std::string& a : args) o.command += " " + a;
  for (const auto& [positional, a, v] : tokenize_options(args, {"--allow-incomplete"})) {
    if (positional)
      o.dirs.push_back(v);
    else if (a == "--out")
      o.out_dir = v;
    else if (a == "--junit")
      o.junit = v;
    else if (a == "--allow-incomplete")
      o.allow_incomplete = true;
    else if (a == "--rubric")
      class_options.rubric = v;
    else if (a == "--cases-root")
      class_options.cases_root = v;
    else
      throw std::invalid_argument("unknown option '" + a + "'");
  }
  if (o.dirs.empty()) throw std::invalid_argument("no shard folders given (DIR...)");
  if (o.out_dir.empty()) throw std::invalid_argument("--out DIR is required");
  return o;
}

// True when the folders are class folders, false when they are run reports; a mix is refused.
bool class_folders(const MergeOptions& o, const ClassMergeOptions& class_options) {
  std::size_t classes = 0;
  for (const std::string& dir : o.dirs) classes += is_class_folder(dir);
  if (classes != 0 && classes != o.dirs.size())
    throw std::invalid_argument(
        "some folders are class folders (glconform grade), others are "
        "not: merge one kind at a time");
  if (classes == 0) {
    if (!class_options.rubric.empty())
      throw std::invalid_argument(
          "--rubric is for class folders (glconform grade --shard); "
          "these folders hold no grade.json");
    return false;
  }
  if (class_options.rubric.empty())
    throw std::invalid_argument(
        "class folders need --rubric RUBRIC.yaml, the rubric they were "
        "graded with");
  if (!o.junit.empty() || o.allow_incomplete)
    throw std::invalid_argument(
        "--junit and --allow-incomplete are for run reports, not class "
        "folders");
  return true;
}

int merge_classes(const MergeOptions& options, const ClassMergeOptions& class_options) {
  Rubric rubric;
  std::vector<ClassFolder> folders;
  if (const auto exit = bad_input_exit("merge", kUsage, [&] {
        rubric = load_rubric(class_options.rubric, class_options.cases_root);
        for (const std::string& dir : options.dirs)
          folders.push_back(read_class_folder(rubric, dir));
        check_class_folders(folders, options.out_dir);
      }))
    return *exit;
  std::vector<StudentGrade> grades;
  try {
    grades = merge_class_folders(rubric, folders, options.out_dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glconform merge: %s\n", e.what());
    return 1;
  }
  const std::filesystem::path out = std::filesystem::absolute(options.out_dir);
  std::printf("%s\n%zu students from %zu shards\nclass: %s\nindex: %s\n",
              summary_text(summarize(grades)).c_str(), grades.size(), folders.size(),
              (out / "class.csv").string().c_str(), (out / "index.html").string().c_str());
  return 0;
}

}  // namespace

int cmd_merge(const Args& args) {
  MergeOptions options;
  ClassMergeOptions class_options;
  bool classes = false;
  if (const auto exit = bad_input_exit("merge", kUsage, [&] {
        options = parse_merge_options(args, class_options);
        classes = class_folders(options, class_options);
      }))
    return *exit;
  if (classes) return merge_classes(options, class_options);
  std::vector<ShardReport> shards;
  if (const auto exit = bad_input_exit("merge", kUsage, [&] {
        shards = read_shards(options.dirs);
        check_shards(shards, options);
      }))
    return *exit;
  const RunReport merged = write_merged(shards, options);
  for (const UnwrittenFile& f : merged.unwritten)
    std::fprintf(stderr, "glconform merge: %s\n", f.error.c_str());
  std::printf("\n%s\n%d of %d cases, %zu comparisons from %zu shards: %s%s\n",
              summary_table(merged).c_str(), merged.cases_done, merged.cases_total,
              merged.records.size(), shards.size(), merged.any_run_failure() ? "FAIL" : "PASS",
              merged.complete ? "" : " (incomplete)");
  if (!options.junit.empty()) std::printf("junit: %s\n", options.junit.c_str());
  std::printf("report: %s\n",
              (std::filesystem::absolute(merged.out_dir) / "report.html").string().c_str());
  return merge_exit_code(merged);
}

}  // namespace glc
