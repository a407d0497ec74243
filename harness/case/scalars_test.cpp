// Plain scalars read by the YAML 1.2 core schema, as language servers read them, without a
// regular expression: a 50,000-digit scalar no longer overflows the stack, and an octal or hex
// integer too large for 64 bits no longer throws.
#include "harness/case/scalars.h"

#include <cmath>
#include <string>

#include <yaml-cpp/yaml.h>
#include <catch2/catch.hpp>

namespace glc {
namespace {

ScalarValue plain(const std::string& text) {
  return resolve_scalar(YAML::Load("[" + text + "]")[0]);
}

TEST_CASE("the core schema's forms") {
  for (const char* null_form : {"~", "null", "Null", "NULL"})
    CHECK(plain(null_form).type == ScalarType::null);
  CHECK(plain("true").boolean);
  CHECK(plain("TRUE").boolean);
  CHECK_FALSE(plain("False").boolean);
  CHECK(plain("False").type == ScalarType::boolean);
  CHECK(plain("yes").type == ScalarType::string);  // YAML 1.1's booleans are text in 1.2
  CHECK(plain("12").number == 12);
  CHECK(plain("-12").integral);
  CHECK(plain("+.5").number == 0.5);
  CHECK(plain("1.").number == 1);
  CHECK(plain("1e3").number == 1000);
  CHECK(plain("2.5E-1").number == 0.25);
  CHECK(plain("0x10").number == 16);
  CHECK(plain("0xfF").number == 255);
  CHECK(plain("0o17").number == 15);
  CHECK(plain(".inf").type == ScalarType::not_finite);
  CHECK(plain("-.Inf").number == -INFINITY);
  CHECK(std::isnan(plain(".NaN").number));
  for (const char* text :
       {".", "e3", "1e", "1e+", "0x", "0o8", "0xg", "--1", "1.2.3", "0b1", "1_000"}) {
    INFO(text);
    CHECK(plain(text).type == ScalarType::string);
  }
  CHECK(plain("\"10\"").type == ScalarType::string);  // quoted: text
}

TEST_CASE("extreme scalars are values or text, never a crash") {
  CHECK(plain("0x1FFFFFFFFFFFFFFFFF").number == std::ldexp(1.0, 69) - 1);     // past 64 bits
  CHECK(plain("0o" + std::string(400, '7')).type == ScalarType::not_finite);  // past 2^1024
  CHECK(plain(std::string(50000, '9') + "x").type == ScalarType::string);
  CHECK(plain(std::string(50000, '9')).type == ScalarType::not_finite);
  CHECK(plain("1e999").type == ScalarType::not_finite);
}

}  // namespace
}  // namespace glc
