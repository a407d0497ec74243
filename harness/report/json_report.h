// DIR/results.json: every case x comparison with status, statistics, timings, renderer strings
// and image paths (relative to DIR). PSNR is null when infinite (identical images), as JSON has
// no infinity. results_reader.h reads it back.
#pragma once

#include <string>

#include "harness/report/record.h"

namespace glc {

std::string results_json(const RunReport& report);

}  // namespace glc
