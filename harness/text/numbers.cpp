#include "harness/text/numbers.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace glc {

std::optional<long> whole_number(std::string_view text) {
  const std::string s(text);
  std::size_t used = 0;
  try {
    const long value = std::stol(s, &used);
    if (used == s.size() && !s.empty() && s.front() != ' ') return value;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

std::optional<double> finite_number(std::string_view text) {
  const std::string s(text);
  std::size_t used = 0;
  try {
    const double value = std::stod(s, &used);
    if (used == s.size() && !s.empty() && s.front() != ' ' && std::isfinite(value)) return value;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

std::string format_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

}  // namespace glc
