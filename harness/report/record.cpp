#include "harness/report/record.h"

namespace glc {

std::string CaseInfo::folder() const {
  const std::size_t slash = name.rfind('/');
  return slash == std::string::npos ? "cases" : name.substr(0, slash);
}

bool RunReport::any_run_failure() const {
  if (!unwritten.empty()) return true;
  for (const ComparisonRecord& r : records)
    if (fails_run(r.status)) return true;
  return false;
}

}  // namespace glc
