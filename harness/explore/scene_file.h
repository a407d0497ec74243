// A case tree written to a file and loaded by the real loader, as every scene explore judges.
#pragma once

#include <string>

#include "harness/case/case_writer.h"
#include "harness/case/load_case.h"

namespace glc {

// Writes `doc` (with `header` as its leading comment) to `path` and loads it; throws CaseError
// when the loader refuses it.
LoadedCase write_and_load(const CaseNode& doc, const std::string& path,
                          const std::string& header = {});

}  // namespace glc
