// One wording of points and percentages for class.csv, index.html and the terminal.
#include "harness/grade/grade_text.h"

#include <catch2/catch.hpp>

TEST_CASE("points read with at most two decimals and no trailing zeros") {
  CHECK(glc::points_text(3) == "3");
  CHECK(glc::points_text(2.5) == "2.5");
  CHECK(glc::points_text(4.0 / 3) == "1.33");
  CHECK(glc::points_text(10.0 / 3 * 3) == "10");
  CHECK(glc::points_text(-0.001) == "0");  // no "-0" for a rounding of nothing
  CHECK(glc::percent_text(200.0 / 3) == "66.7");
  CHECK(glc::percent_text(100) == "100.0");
}
