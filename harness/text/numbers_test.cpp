#include "harness/text/numbers.h"

#include <catch2/catch.hpp>

TEST_CASE("a command-line number is the whole text") {
  CHECK(glc::whole_number("12") == 12);
  CHECK(glc::whole_number("-3") == -3);
  for (const char* bad : {"", "12x", "1.5", " 1", "x", "99999999999999999999"}) {
    INFO(bad);
    CHECK_FALSE(glc::whole_number(bad));
  }
  CHECK(glc::finite_number("0.5") == 0.5);
  CHECK(glc::finite_number("1e3") == 1000);
  for (const char* bad : {"", "0.5s", "nan", "inf", " 2"}) {
    INFO(bad);
    CHECK_FALSE(glc::finite_number(bad));
  }
}
