// Runs a plan: -j N cases at a time, a progress line, and the reports (results.json,
// report.html, JUnit) rewritten atomically after every case, so an interrupted run leaves a
// valid partial report (marked incomplete).
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "harness/cli/run_plan.h"
#include "harness/report/record.h"

namespace glc {

struct RunnerOptions {
  std::string out_dir = "report";
  std::string junit;    // empty: no JUnit file
  int jobs = 1;         // cases in flight at once
  std::string command;  // recorded in the reports
  std::FILE* progress = stderr;
  bool terminal = false;  // rewrite the progress line in place
};

RunReport run_suite(const std::vector<PlannedCase>& plan, const RunnerOptions& options);

// Writes results.json and report.html under report.out_dir, and the JUnit file when named.
void write_reports(const RunReport& report, const std::string& junit_path);

}  // namespace glc
