// Runs a plan: -j N cases at a time, a progress line, and the reports (results.json,
// report.html, JUnit) rewritten atomically after the first case, then at most once a second
// and at the end, so an interrupted run leaves a valid partial report (marked incomplete) at
// most a second behind. A file of the report that cannot be written (a
// report file or an image: a full disk) is named with its error on the progress stream, and
// the run stops after the cases in flight; a report file this run never wrote is removed rather
// than left from an earlier run.
#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "harness/report/record.h"
#include "harness/report/report_files.h"
#include "harness/suite/run_plan.h"

namespace glc {

struct RunnerOptions {
  std::string out_dir = "report";
  std::string junit;    // empty: no JUnit file
  int jobs = 1;         // cases in flight at once
  std::string command;  // recorded in the reports
  ShardInfo shard{};    // recorded in results.json, so `glconform merge` can check the shards
  std::optional<SelectionInfo> selection{};  // recorded the same way
  std::FILE* progress = stderr;
  bool terminal = false;  // rewrite the progress line in place
};

RunReport run_suite(const std::vector<PlannedCase>& plan, const RunnerOptions& options);

// The exit codes of `glconform run` (docs/architecture.md "Command line"), bad input (2) aside.
constexpr int kRunPassExit = 0;
constexpr int kRunFailExit = 1;           // a fail, timeout, crash or unexpected pass
constexpr int kReportNotWrittenExit = 4;  // a file of the report could not be written

// kReportNotWrittenExit when report.unwritten lists a file, whatever the comparisons did.
int run_exit_code(const RunReport& report);

}  // namespace glc
