// The report of `glconform stability`, Markdown: first the cases where float breaks down (float
// more than 1 LSB from double), largest first, with the term to blame; then every case in full.
#pragma once

#include <string>
#include <vector>

#include "harness/stability/stability_case.h"

namespace glc {

std::string stability_report(const std::vector<StabilityCase>& cases);

// The invariants every case must hold, as messages; empty when all hold: no NaN or infinity in
// any reference output; each comparison's worst pixel really differs by its max; shares within
// [0, 1]; a NaN or infinity met in a factor either never reaches a colour or is where the
// reference's undefined mask says the spec leaves the value undefined.
std::vector<std::string> stability_violations(const StabilityCase& c);

}  // namespace glc
