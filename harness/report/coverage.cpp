#include "harness/report/coverage.h"

#include <map>
#include <set>

namespace glc {

std::vector<CoverageRow> coverage_rows(const RunReport& report) {
  std::vector<CoverageRow> rows;
  std::map<std::string, std::size_t> row_of;
  std::set<std::string> seen;
  for (const ComparisonRecord& r : report.records) {
    const CaseInfo& c = r.case_info;
    if (!seen.insert(c.name).second) continue;
    for (const std::string& f : c.features) {
      const auto [it, added] = row_of.emplace(f, rows.size());
      if (added) rows.push_back({f, 0, 0, 0});
      CoverageRow& row = rows[it->second];
      ++row.cases;
      row.probed_cases += c.probes > 0;
      row.probes += c.probes;
    }
  }
  return rows;
}

}  // namespace glc
