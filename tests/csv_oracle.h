// class.csv read back for the tests by a reader of their own, so that a mistake in the
// grader's CSV writer (harness/grade/grade_csv.h) cannot be hidden by the same mistake in its
// reader.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "tests/run_helpers.h"

namespace glc::test {

// RFC 4180 records: fields split on commas outside quotes, "" inside quotes is a quote.
inline std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1, std::vector<std::string>(1));
  bool quoted_field = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted_field) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"')
        rows.back().back() += text[++i];
      else if (c == '"')
        quoted_field = false;
      else
        rows.back().back() += c;
    } else if (c == '"') {
      quoted_field = true;
    } else if (c == ',') {
      rows.back().emplace_back();
    } else if (c == '\n') {
      rows.emplace_back(1);
    } else if (c != '\r') {
      rows.back().back() += c;
    }
  }
  if (rows.back().size() == 1 && rows.back()[0].empty()) rows.pop_back();
  return rows;
}

// class.csv's rows by student: column name -> value.
inline std::map<std::string, std::map<std::string, std::string>> csv_by_student(
    const fs::path& csv) {
  const auto rows = parse_csv(read_text(csv));
  std::map<std::string, std::map<std::string, std::string>> out;
  REQUIRE(!rows.empty());
  for (std::size_t r = 1; r < rows.size(); ++r) {
    REQUIRE(rows[r].size() == rows[0].size());
    for (std::size_t c = 0; c < rows[0].size(); ++c) out[rows[r][0]][rows[0][c]] = rows[r][c];
  }
  return out;
}

}  // namespace glc::test
