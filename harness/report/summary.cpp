#include "harness/report/summary.h"

#include <iterator>

#include <cstdio>
#include <map>

namespace glc {
namespace {

struct Row {
  std::map<Status, int> counts;
  const ComparisonRecord* worst = nullptr;  // largest max difference among compared records
};

std::string worst_text(const Row& row) {
  if (row.worst == nullptr) return "-";
  return row.worst->case_info.name + " (" + std::to_string(row.worst->stats.max_difference) +
         " LSB)";
}

}  // namespace

std::string summary_table(const RunReport& report) {
  std::map<std::string, Row> rows;
  std::size_t width = 12;
  for (const ComparisonRecord& r : report.records) {
    Row& row = rows[r.pair()];
    ++row.counts[r.status];
    if (r.compared && (!row.worst || r.stats.max_difference > row.worst->stats.max_difference))
      row.worst = &r;
    width = std::max(width, r.pair().size());
  }
  static const char* const kHeads[] = {"pass",    "xfail", "xpass", "fail", "probe",
                                       "timeout", "crash", "n/s",   "skip"};
  static_assert(std::size(kHeads) == std::size(kAllStatuses), "a heading per status");
  std::string out;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%-*s", static_cast<int>(width), "backend pair");
  out += buf;
  for (const char* h : kHeads) {
    std::snprintf(buf, sizeof buf, " %7s", h);
    out += buf;
  }
  out += "  worst case (max difference)\n";
  for (const auto& [pair, row] : rows) {
    std::snprintf(buf, sizeof buf, "%-*s", static_cast<int>(width), pair.c_str());
    out += buf;
    for (const Status s : kAllStatuses) {
      const auto it = row.counts.find(s);
      std::snprintf(buf, sizeof buf, " %7d", it == row.counts.end() ? 0 : it->second);
      out += buf;
    }
    out += "  " + worst_text(row) + "\n";
  }
  return out;
}

}  // namespace glc
