// glconform run: plan (load every case first; a bad one exits 2 before anything renders), run,
// print the summary table and where the report is. Exit 0 / 1 / 2 as docs/architecture.md says.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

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
  try {
    options = parse_run_options(args);
    plan = plan_run(options.selection);
  } catch (const CaseError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "glconform run: %s\n%s\n", e.what(), kUsage);
    return 2;
  }
  for (const PlannedCase& c : plan)
    for (const CaseWarning& w : c.loaded.warnings)
      std::fprintf(stderr, "%s\n", w.to_string().c_str());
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
  return report.any_run_failure() ? 1 : 0;
}

}  // namespace glc
