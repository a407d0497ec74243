// class.csv fields: quoted where CSV needs it, and never read as a formula by a spreadsheet.
#include "harness/grade/grade_csv.h"

#include <catch2/catch.hpp>

TEST_CASE("a CSV field is quoted where needed and a would-be formula is made text") {
  CHECK(glc::csv_field("alice") == "alice");
  CHECK(glc::csv_field("Smith, Jo") == "\"Smith, Jo\"");
  CHECK(glc::csv_field("say \"hi\"") == "\"say \"\"hi\"\"\"");
  CHECK(glc::csv_field("=HYPERLINK(\"http://x\",\"y\")") ==
        "\"'=HYPERLINK(\"\"http://x\"\",\"\"y\"\")\"");
  CHECK(glc::csv_field("+1") == "'+1");
  CHECK(glc::csv_field("-2") == "'-2");
  CHECK(glc::csv_field("@SUM(A1)") == "'@SUM(A1)");
  CHECK(glc::csv_field("\t=1") == "'\t=1");
  CHECK(glc::csv_field("\r=1") == "\"'\r=1\"");
  CHECK(glc::csv_field("a=b") == "a=b");  // only a leading sign makes a formula
  CHECK(glc::csv_field("") == "");
}
