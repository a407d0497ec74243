// What a run covers, per feature of the scenes (feature_labels.h, each with its spec section):
// how many cases use it and how many of those carry hand-derived probes (expect.probes), so a
// feature tested only against the reference's own goldens shows as such.
#pragma once

#include <string>
#include <vector>

#include "harness/report/record.h"

namespace glc {

struct CoverageRow {
  std::string feature;
  int cases = 0;
  int probed_cases = 0;
  int probes = 0;  // the probes of those cases
};

// One row per feature, in the order feature_labels gives them; each case counted once.
std::vector<CoverageRow> coverage_rows(const RunReport& report);

}  // namespace glc
