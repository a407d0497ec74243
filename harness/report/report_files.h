// The files of a run's report, each written atomically (harness/image/atomic_file.h):
// results.json and report.html under the report's folder, and the JUnit file when one is named.
#pragma once

#include <string>
#include <vector>

#include "harness/report/record.h"

namespace glc {

// Writes every file it can; returns the ones it could not write, each with its error. A file
// not written keeps what it held before.
std::vector<UnwrittenFile> try_write_reports(const RunReport& report,
                                             const std::string& junit_path);

// Throws std::runtime_error, naming the file and the OS error, for the first file not written.
void write_reports(const RunReport& report, const std::string& junit_path);

}  // namespace glc
