// The coverage table over a set of cases: for every row of coverage_items() the cases that
// reach it, the rows no case reaches flagged; as the terminal table, coverage.md and
// coverage.json (through harness/text/json.h). docs/coverage.md describes it.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "harness/coverage/coverage_counts.h"
#include "harness/coverage/coverage_items.h"

namespace glc {

struct CoverageRow {
  CoverageItem item;
  std::vector<std::string> cases;  // the cases that reach it, in the order given
  int hits = 0;                    // draws (or syntactic uses) over all those cases

  bool reached() const { return !cases.empty(); }
};

struct CoverageTable {
  std::vector<CoverageRow> rows;
  int case_count = 0;

  int unreached() const;
};

// One row per item, in the items' order; `cases` holds each case's name and its counts.
CoverageTable tabulate(const std::vector<std::pair<std::string, CoverageCounts>>& cases,
                       const std::vector<CoverageItem>& items = coverage_items());

// One line per row: group, label, number of cases, the first few of them or NOT REACHED; then
// a summary line "N rows, R reached, U not reached (in C cases)".
std::string coverage_text(const CoverageTable& table);

// The same as a Markdown document: a section per group, every case named.
std::string coverage_markdown(const CoverageTable& table);

// {"cases": C, "rows": R, "unreached": U, "items": [{"id", "group", "label", "spec",
// "reached", "hits", "cases": [...]}]}.
std::string coverage_json(const CoverageTable& table);

}  // namespace glc
