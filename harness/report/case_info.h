// A case's identity and traceability for reports: name, file, description, tags and the
// features (with their spec sections) its scene uses.
#pragma once

#include "harness/case/load_case.h"
#include "harness/report/record.h"

namespace glc {

CaseInfo case_info_of(const LoadedCase& loaded);

}  // namespace glc
