#include "harness/report/json_fields.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "harness/case/load_case.h"

namespace glc {
namespace {

bool is_string(const YAML::Node& v) {
  return v.IsScalar() && v.Tag() == "!";
}

}  // namespace

void JsonFields::fail(const YAML::Node& at, const std::string& what) const {
  const YAML::Mark m = at.Mark();
  throw CaseError(path_, m.is_null() ? 1 : m.line + 1, m.is_null() ? 1 : m.column + 1, what);
}

YAML::Node JsonFields::member(const YAML::Node& object, const char* key,
                              const char* expected) const {
  if (!object.IsMap()) fail(object, std::string("expected an object holding \"") + key + "\"");
  const YAML::Node value = object[key];
  if (!value) fail(object, std::string("no member \"") + key + "\"; expected " + expected);
  return value;
}

std::string JsonFields::text(const YAML::Node& object, const char* key) const {
  const YAML::Node v = member(object, key, "a string");
  if (!is_string(v)) fail(v, std::string("\"") + key + "\" must be a string");
  return v.Scalar();
}

// A string, or null for none (the writer's text_or_null).
std::string JsonFields::text_or_empty(const YAML::Node& object, const char* key) const {
  const YAML::Node v = member(object, key, "a string or null");
  if (v.IsNull()) return {};
  if (!is_string(v)) fail(v, std::string("\"") + key + "\" must be a string or null");
  return v.Scalar();
}

double JsonFields::number_value(const YAML::Node& v, const std::string& what) const {
  if (!v.IsScalar() || v.Tag() != "?") fail(v, what + " must be a number");
  const std::string& s = v.Scalar();
  char* end = nullptr;
  errno = 0;
  const double d = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(d))
    fail(v, what + " must be a number, found '" + s + "'");
  return d;
}

double JsonFields::number(const YAML::Node& object, const char* key) const {
  return number_value(member(object, key, "a number"), std::string("\"") + key + "\"");
}

// A number, or null for infinity (Json::number writes a non-finite number as null).
double JsonFields::number_or_infinity(const YAML::Node& object, const char* key) const {
  const YAML::Node v = member(object, key, "a number or null");
  if (v.IsNull()) return std::numeric_limits<double>::infinity();
  return number_value(v, std::string("\"") + key + "\"");
}

// The writer keeps 10 significant digits, so a large count reads back rounded (a distance of
// 2^63 - 1 ulps as 9.223372037e+18); clamped to long long, it is written back the same.
long long JsonFields::whole_value(const YAML::Node& v, const std::string& what) const {
  const double d = number_value(v, what);
  if (d != std::floor(d)) fail(v, what + " must be a whole number");
  constexpr double kLimit = 9223372036854775807.0;  // 2^63 as a double
  if (d >= kLimit) return std::numeric_limits<long long>::max();
  if (d <= -kLimit) return std::numeric_limits<long long>::min();
  return static_cast<long long>(d);
}

long long JsonFields::whole(const YAML::Node& object, const char* key) const {
  return whole_value(member(object, key, "a whole number"), std::string("\"") + key + "\"");
}

int JsonFields::integer(const YAML::Node& object, const char* key) const {
  const YAML::Node v = member(object, key, "a whole number");
  const long long n = whole_value(v, std::string("\"") + key + "\"");
  if (n < std::numeric_limits<int>::min() || n > std::numeric_limits<int>::max())
    fail(v, std::string("\"") + key + "\" is out of range");
  return static_cast<int>(n);
}

bool JsonFields::boolean(const YAML::Node& object, const char* key) const {
  const YAML::Node v = member(object, key, "true or false");
  if (!v.IsScalar() || v.Tag() != "?" || (v.Scalar() != "true" && v.Scalar() != "false"))
    fail(v, std::string("\"") + key + "\" must be true or false");
  return v.Scalar() == "true";
}

YAML::Node JsonFields::list(const YAML::Node& object, const char* key) const {
  const YAML::Node v = member(object, key, "a list");
  if (!v.IsSequence()) fail(v, std::string("\"") + key + "\" must be a list");
  return v;
}

std::vector<std::string> JsonFields::texts(const YAML::Node& object, const char* key) const {
  std::vector<std::string> out;
  for (const YAML::Node& item : list(object, key)) {
    if (!is_string(item)) fail(item, std::string("\"") + key + "\" must hold strings");
    out.push_back(item.Scalar());
  }
  return out;
}

// A list of `sizes` whole numbers in [low, high] (one of two lengths when `other` is set).
std::vector<int> JsonFields::integers(const YAML::Node& v, const std::string& what,
                                      std::size_t size, std::size_t other, int low,
                                      int high) const {
  if (!v.IsSequence() || (v.size() != size && v.size() != other))
    fail(v, what + " must be a list of " + std::to_string(size) +
                (other != size ? " or " + std::to_string(other) : "") + " whole numbers");
  std::vector<int> out;
  for (const YAML::Node& item : v) {
    const long long n = whole_value(item, what + "'s items");
    if (n < low || n > high)
      fail(item, what + "'s items must lie in [" + std::to_string(low) + ", " +
                     std::to_string(high) + "]");
    out.push_back(static_cast<int>(n));
  }
  return out;
}

}  // namespace glc
