// What `glconform explore` leaves in its folder (docs/explore.md "Output"): findings/NN-*.yaml,
// minimized cases ready to move into cases/ (recorded deviations under findings/known/), each
// with a header saying what differs, where and which state keys it needs; images/NN/ with the
// expected, actual and heatmap PNGs of each; report.md listing them all.
#pragma once

#include <string>

#include "harness/explore/explore.h"

namespace glc {

// The header comment of a finding's case file.
std::string finding_header(const Finding& finding, const ExploreOptions& options);

// Writes the findings, their images and report.md under options.out_dir (setting each
// finding's `file`); returns the report's path. Throws std::runtime_error when a file cannot
// be written.
std::string write_explore_report(ExploreResult& result, const ExploreOptions& options);

// The terminal summary: totals and one line per finding.
std::string explore_summary(const ExploreResult& result);

// How many families (signature.h family_of) the findings fall into.
std::size_t family_count(const std::vector<Finding>& findings);

}  // namespace glc
