// glconform merge: read every shard's results.json and check the set (a bad one exits 2 before
// anything is written), then write the merged report as one run would have, print the summary
// table and where the report is. Exit 0 / 1 / 2 / 4 as docs/architecture.md "merge" says.
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "harness/cli/bad_input.h"
#include "harness/cli/cli.h"
#include "harness/cli/option_tokens.h"
#include "harness/report/summary.h"
#include "harness/suite/merge_shards.h"

namespace glc {
namespace {

constexpr const char* kUsage =
    "usage: glconform merge DIR... --out DIR [--junit FILE] [--allow-incomplete]";

MergeOptions parse_merge_options(const Args& args) {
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
    else
      throw std::invalid_argument("unknown option '" + a + "'");
  }
  if (o.dirs.empty()) throw std::invalid_argument("no shard folders given (DIR...)");
  if (o.out_dir.empty()) throw std::invalid_argument("--out DIR is required");
  return o;
}

}  // namespace

int cmd_merge(const Args& args) {
  MergeOptions options;
  std::vector<ShardReport> shards;
  if (const auto exit = bad_input_exit("merge", kUsage, [&] {
        options = parse_merge_options(args);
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
