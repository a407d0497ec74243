// glconform run: plan (load every case first; a bad one exits 2 before anything renders), run,
// print the summary table and where the report is. Exit 0 / 1 / 2 / 4 as docs/architecture.md
// says.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "harness/cli/bad_input.h"
#include "harness/cli/cli.h"
#include "harness/cli/run_options.h"
#include "harness/report/summary.h"

namespace glc {
namespace {

constexpr const char* kUsage =
    "usage: glconform run [PATHS...] [--backends A,B] [--out DIR] [--junit FILE] [-j N] "
    "[--shard I/N] [--filter RE] [--cases-root DIR]";

std::string command_line(const Args& args) {
  std::string text = "glconform run";
  for (const std::string& a : args) text += " " + a;
  return text;
}

void print_summary(const RunReport& report, const std::string& junit) {
  long comparisons = static_cast<long>(report.records.size());
  std::printf("\n%s\n%d cases, %ld comparisons in %.1f s: %s\n", summary_table(report).c_str(),
              report.cases_done, comparisons, report.elapsed_seconds,
              report.any_run_failure() ? "FAIL" : "PASS");
  if (!junit.empty()) std::printf("junit: %s\n", junit.c_str());
  std::printf("report: %s\n",
              (std::filesystem::absolute(report.out_dir) / "report.html").string().c_str());
}

}  // namespace

int cmd_run(const Args& args) {
  RunOptions options;
  std::vector<PlannedCase> plan;
  if (const auto exit = bad_input_exit("run", kUsage, [&] {
        options = parse_run_options(args);
        plan = plan_run(options.selection);
      }))
    return *exit;
  for (const PlannedCase& c : plan) print_warnings(c.loaded.warnings);
  // An empty shard is normal in a CI matrix wider than a filtered suite; an empty selection
  // otherwise is a mistake in the paths or the filter.
  if (plan.empty() && options.selection.shard_count == 1) {
    std::fprintf(stderr, "glconform run: no case selected\n");
    return 2;
  }
  options.runner.command = command_line(args);
  options.runner.terminal = ::isatty(::fileno(options.runner.progress)) != 0;
  const RunReport report = run_suite(plan, options.runner);
  print_summary(report, options.runner.junit);
  return run_exit_code(report);
}

}  // namespace glc
