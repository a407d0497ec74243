#include "harness/coverage/coverage_table.h"

#include <algorithm>
#include <cstdio>

#include "harness/text/json.h"

namespace glc {
namespace {

constexpr std::size_t kCasesShown = 3;

std::string padded(const std::string& s, std::size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

std::string case_list(const CoverageRow& row, std::size_t shown) {
  if (!row.reached()) return "NOT REACHED";
  std::string out;
  for (std::size_t i = 0; i < row.cases.size() && i < shown; ++i)
    out += (i ? ", " : "") + row.cases[i];
  if (row.cases.size() > shown) out += " (+" + std::to_string(row.cases.size() - shown) + ")";
  return out;
}

std::string summary(const CoverageTable& t) {
  return std::to_string(t.rows.size()) + " rows, " +
         std::to_string(static_cast<int>(t.rows.size()) - t.unreached()) + " reached, " +
         std::to_string(t.unreached()) + " not reached (in " + std::to_string(t.case_count) +
         " cases)";
}

}  // namespace

int CoverageTable::unreached() const {
  return static_cast<int>(
      std::count_if(rows.begin(), rows.end(), [](const CoverageRow& r) { return !r.reached(); }));
}

CoverageTable tabulate(const std::vector<std::pair<std::string, CoverageCounts>>& cases,
                       const std::vector<CoverageItem>& items) {
  CoverageTable table;
  table.case_count = static_cast<int>(cases.size());
  for (const CoverageItem& item : items) {
    CoverageRow row{item, {}, 0};
    for (const auto& [name, counts] : cases) {
      const auto it = counts.hits.find(item.id);
      if (it == counts.hits.end() || it->second == 0) continue;
      row.cases.push_back(name);
      row.hits += it->second;
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

std::string coverage_text(const CoverageTable& table) {
  std::size_t group_width = 5, label_width = 4;
  for (const CoverageRow& r : table.rows) {
    group_width = std::max(group_width, r.item.group.size());
    label_width = std::min<std::size_t>(std::max(label_width, r.item.label.size()), 56);
  }
  std::string out =
      padded("group", group_width + 1) + padded("row", label_width + 1) + "cases  exercised by\n";
  for (const CoverageRow& r : table.rows) {
    char count[16];
    std::snprintf(count, sizeof count, "%5zu  ", r.cases.size());
    out += padded(r.item.group, group_width + 1) + padded(r.item.label, label_width + 1) + count +
           case_list(r, kCasesShown) + "\n";
  }
  return out + summary(table) + "\n";
}

std::string coverage_markdown(const CoverageTable& table) {
  std::string out = "# Coverage of the suite\n\n" + summary(table) +
                    ". Rows and what counts: docs/coverage.md.\n";
  std::string group;
  for (const CoverageRow& r : table.rows) {
    if (r.item.group != group) {
      group = r.item.group;
      out += "\n## " + group + "\n\n| row | spec | cases | exercised by |\n|---|---|---|---|\n";
    }
    std::string label = r.item.label;
    for (std::size_t at = 0; (at = label.find('|', at)) != std::string::npos; at += 2)
      label.replace(at, 1, "\\|");
    out += "| " + label + " | " + r.item.spec + " | " + std::to_string(r.cases.size()) + " | " +
           (r.reached() ? case_list(r, r.cases.size()) : "**NOT REACHED**") + " |\n";
  }
  return out;
}

std::string coverage_json(const CoverageTable& table) {
  Json items = Json::array();
  for (const CoverageRow& r : table.rows) {
    Json cases = Json::array();
    for (const std::string& c : r.cases) cases.push(Json::string(c));
    Json item = Json::object();
    item.set("id", Json::string(r.item.id))
        .set("group", Json::string(r.item.group))
        .set("label", Json::string(r.item.label))
        .set("spec", Json::string(r.item.spec))
        .set("reached", Json::boolean(r.reached()))
        .set("hits", Json::number(r.hits))
        .set("cases", std::move(cases));
    items.push(std::move(item));
  }
  Json root = Json::object();
  root.set("cases", Json::number(table.case_count))
      .set("rows", Json::number(static_cast<double>(table.rows.size())))
      .set("unreached", Json::number(table.unreached()))
      .set("items", std::move(items));
  return root.dump() + "\n";
}

}  // namespace glc
