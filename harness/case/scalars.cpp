#include "harness/case/scalars.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string_view>

namespace glc {
namespace {

// The YAML 1.2 core schema's tag resolution (YAML 1.2.2, section 10.3.2).
bool is_one_of(std::string_view text, std::initializer_list<std::string_view> words) {
  return std::find(words.begin(), words.end(), text) != words.end();
}

bool is_digit(char c, int base) {
  if (base == 16) return std::isxdigit(static_cast<unsigned char>(c)) != 0;
  return c >= '0' && c < '0' + base;
}

// Skips digits of `base` from `i`; returns how many there were.
std::size_t skip_digits(std::string_view text, std::size_t& i, int base = 10) {
  const std::size_t start = i;
  while (i < text.size() && is_digit(text[i], base)) ++i;
  return i - start;
}

// The YAML 1.2 core schema's int and float forms, by hand rather than by regular expression:
// std::regex recurses once per character and overflows the stack on a long scalar.
//   [-+]?[0-9]+   and   [-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?
bool is_decimal_number(std::string_view text) {
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
  const std::size_t whole = skip_digits(text, i);
  std::size_t fraction = 0;
  if (i < text.size() && text[i] == '.') {
    ++i;
    fraction = skip_digits(text, i);
  }
  if (whole == 0 && fraction == 0) return false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
    if (skip_digits(text, i) == 0) return false;
  }
  return i == text.size();
}

// 0o[0-7]+ and 0x[0-9a-fA-F]+, as a double (a value past 2^53 rounds, past 2^1024 is infinite;
// nothing throws).
std::optional<double> prefixed_integer(std::string_view text, std::string_view prefix, int base) {
  if (!text.starts_with(prefix) || text.size() == prefix.size()) return std::nullopt;
  double value = 0;
  for (const char c : text.substr(prefix.size())) {
    if (!is_digit(c, base)) return std::nullopt;
    const int digit = std::isdigit(static_cast<unsigned char>(c))
                          ? c - '0'
                          : std::tolower(static_cast<unsigned char>(c)) - 'a' + 10;
    value = value * base + digit;
  }
  return value;
}

ScalarValue number_value(double v) {
  ScalarValue s;
  s.number = v;
  s.type = std::isfinite(v) ? ScalarType::number : ScalarType::not_finite;
  s.integral = std::isfinite(v) && std::floor(v) == v;
  return s;
}

ScalarValue plain_scalar(const std::string& text) {
  ScalarValue s;
  if (is_one_of(text, {"~", "null", "Null", "NULL", ""})) s.type = ScalarType::null;
  if (is_one_of(text, {"true", "True", "TRUE", "false", "False", "FALSE"})) {
    s.type = ScalarType::boolean;
    s.boolean = text[0] == 't' || text[0] == 'T';
  }
  if (is_decimal_number(text)) return number_value(std::strtod(text.c_str(), nullptr));
  if (const std::optional<double> octal = prefixed_integer(text, "0o", 8))
    return number_value(*octal);
  if (const std::optional<double> hex = prefixed_integer(text, "0x", 16)) return number_value(*hex);
  if (is_one_of(text, {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"}))
    return number_value(std::numeric_limits<double>::infinity());
  if (is_one_of(text, {"-.inf", "-.Inf", "-.INF"}))
    return number_value(-std::numeric_limits<double>::infinity());
  if (is_one_of(text, {".nan", ".NaN", ".NAN"}))
    return number_value(std::numeric_limits<double>::quiet_NaN());
  return s;
}

}  // namespace

ScalarValue resolve_scalar(const YAML::Node& node) {
  if (node.IsNull()) return ScalarValue{ScalarType::null};
  const std::string& tag = node.Tag();
  if (tag == "?") return plain_scalar(node.Scalar());
  if (tag == "tag:yaml.org,2002:int" || tag == "tag:yaml.org,2002:float") {
    ScalarValue s = plain_scalar(node.Scalar());
    if (s.type == ScalarType::number || s.type == ScalarType::not_finite) return s;
  }
  return ScalarValue{};
}

namespace {

// A message quotes a long value by its start and its length, not all 50,000 characters.
std::string shortened(const std::string& text, const char* quote) {
  constexpr std::size_t kLongest = 60;
  if (text.size() > kLongest)
    return quote + text.substr(0, 40) + "..." + quote + " (" + std::to_string(text.size()) +
           " characters)";
  return quote + text + quote;
}

}  // namespace

std::string describe_node(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return shortened(node.Scalar(), "'");
}

std::string shown_scalar(const YAML::Node& node) {
  return shortened(node.Scalar(), "");
}

}  // namespace glc
