// Reads a results.json back into the RunReport json_report.h wrote it from, so a report can be
// rewritten (`glconform merge` joins the shards of a run): every member the writer writes is
// read back, and what the writer derives (counts, coverage, failing_share) is derived again, so
// writing what was read gives the same bytes. JSON is read with yaml-cpp (JSON is YAML 1.2).
#pragma once

#include <string>

#include "harness/report/record.h"

namespace glc {

// `text` is a results.json; `path` names it in errors and its folder becomes the report's
// out_dir. Throws CaseError at FILE:LINE:COL for what is not a results.json as this version
// writes it: a syntax error, a missing member, a value of the wrong type, an unknown status.
RunReport parse_results_json(const std::string& text, const std::string& path);

// The same from a file; a file that is missing or cannot be read is a CaseError at 1:1.
RunReport read_results_json(const std::string& path);

}  // namespace glc
