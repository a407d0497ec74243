// Runs a plan: -j N cases at a time, a progress line, and the reports (results.json,
// report.html, JUnit) rewritten atomically after every case, so an interrupted run leaves a
// valid partial report (marked incomplete).
#pragma once

#include <cstdio>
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
  std::FILE* progress = stderr;
  bool terminal = false;  // rewrite the progress line in place
};

RunReport run_suite(const std::vector<PlannedCase>& plan, const RunnerOptions& options);

}  // namespace glc
