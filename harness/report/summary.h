// The table printed at the end of a run: one row per backend pair, counts per status and the
// worst case by max difference.
#pragma once

#include <string>

#include "harness/report/record.h"

namespace glc {

std::string summary_table(const RunReport& report);

}  // namespace glc
