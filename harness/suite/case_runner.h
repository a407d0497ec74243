// One planned case from renders to records: each variant rendered once, its PNG written, every
// comparison judged, heatmaps and error masks written beside the images. Thread-safe: cases
// run in parallel, each writing only under its own images/<case>/ folder.
#pragma once

#include <string>
#include <vector>

#include "harness/report/case_info.h"
#include "harness/report/record.h"
#include "harness/suite/run_plan.h"

namespace glc {

// Image paths in the records are relative to out_dir.
std::vector<ComparisonRecord> run_case(const PlannedCase& planned, const std::string& out_dir);

}  // namespace glc
