#include "harness/text/escape.h"
#include "harness/text/utf8.h"

#include <catch2/catch.hpp>

using glc::printable;

TEST_CASE("printable keeps text and valid UTF-8 as it is") {
  CHECK(printable("spot_cutoff must be in [0, 90] or 180") ==
        "spot_cutoff must be in [0, 90] or 180");
  CHECK(printable("caf\xC3\xA9 \xE2\x86\x92 \xF0\x9F\x92\xA1") ==
        "caf\xC3\xA9 \xE2\x86\x92 \xF0\x9F\x92\xA1");
}

TEST_CASE("printable escapes bytes that are not UTF-8") {
  // yaml-cpp copies the offending byte into its message.
  CHECK(printable("unknown escape character: \xBF") == "unknown escape character: \\xBF");
  CHECK(printable("\xC3") == "\\xC3");                             // a sequence cut short
  CHECK(printable("\xC0\xAF") == "\\xC0\\xAF");                    // an overlong '/'
  CHECK(printable("\xED\xA0\x80") == "\\xED\\xA0\\x80");           // a UTF-16 surrogate
  CHECK(printable("\xF5\x80\x80\x80") == "\\xF5\\x80\\x80\\x80");  // above U+10FFFF
  CHECK(printable("\xE2\x86") == "\\xE2\\x86");
}

TEST_CASE("printable escapes control characters") {
  CHECK(printable("a\nb\tc\rd") == "a\\nb\\tc\\rd");
  CHECK(printable(std::string("\x1B[31mred", 8)) == "\\x1B[31mred");  // a terminal escape
  CHECK(printable(std::string("nul\0end", 7)) == "nul\\x00end");
  CHECK(printable("\x7F") == "\\x7F");
  CHECK(printable("\xC2\x85") == "\\xC2\\x85");  // U+0085, a C1 control
}

TEST_CASE("the first byte that is not UTF-8 is found, or none") {
  CHECK_FALSE(glc::first_invalid_utf8("caf\xC3\xA9 \xE2\x86\x92"));
  CHECK(glc::first_invalid_utf8("caf\xE9") == 3);  // Latin-1
  CHECK(glc::first_invalid_utf8("ok\xC0\xAF") == 2);
}
