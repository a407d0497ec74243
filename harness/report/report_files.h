// The files of a run's report, each written atomically (atomic_file.h): results.json and
// report.html under the report's folder, and the JUnit file when one is named.
#pragma once

#include <string>

#include "harness/report/record.h"

namespace glc {

void write_reports(const RunReport& report, const std::string& junit_path);

}  // namespace glc
