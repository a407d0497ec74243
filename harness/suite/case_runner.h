// One planned case from renders to records: each variant rendered once, its PNG written, every
// comparison judged, heatmaps and error masks written beside the images. Thread-safe: cases
// run in parallel, each writing only under its own images/<case>/ folder. An image that cannot
// be written is listed in the result, and its record says so.
#pragma once

#include <string>
#include <vector>

#include "harness/report/case_info.h"
#include "harness/report/record.h"
#include "harness/suite/run_plan.h"

namespace glc {

struct CaseResult {
  std::vector<ComparisonRecord> records;  // image paths relative to out_dir
  std::vector<UnwrittenFile> unwritten;   // images that could not be written
};

CaseResult run_case(const PlannedCase& planned, const std::string& out_dir);

}  // namespace glc
