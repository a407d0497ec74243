// Checks for the tests of the scene and of the reference: on failure they print the
// hand-derived value, the computed value and the spec section.
#pragma once

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>
#include <glm/glm.hpp>

namespace glc::test {

inline std::string str(const glm::dvec4& c) {
  std::ostringstream out;
  out.precision(17);
  out << "(" << c.r << ", " << c.g << ", " << c.b << ", " << c.a << ")";
  return out.str();
}
inline std::string str(const glm::dvec3& v) {
  return str(glm::dvec4(v, 0.0));
}

inline double max_abs_difference(const glm::dvec4& a, const glm::dvec4& b) {
  const glm::dvec4 d = glm::abs(a - b);
  return std::max(std::max(d.r, d.g), std::max(d.b, d.a));
}

// Compares a computed colour with a hand-derived one; on failure Catch prints both and the
// spec section.
#define GLC_CHECK_COLOR(computed, expected, tolerance, section)                          \
  do {                                                                                   \
    const glm::dvec4 glc_computed_(computed);                                            \
    const glm::dvec4 glc_expected_(expected);                                            \
    INFO("spec " << (section) << ": hand-derived " << ::glc::test::str(glc_expected_)    \
                 << ", computed " << ::glc::test::str(glc_computed_));                   \
    CHECK(::glc::test::max_abs_difference(glc_computed_, glc_expected_) <= (tolerance)); \
  } while (false)

#define GLC_CHECK_VALUE(computed, expected, tolerance, section)                      \
  do {                                                                               \
    const double glc_computed_ = (computed);                                         \
    const double glc_expected_ = (expected);                                         \
    INFO("spec " << (section) << ": hand-derived " << glc_expected_ << ", computed " \
                 << glc_computed_);                                                  \
    CHECK(std::abs(glc_computed_ - glc_expected_) <= (tolerance));                   \
  } while (false)

// Accurate to a few ulp of double for the short sums these tests make.
inline constexpr double kExact = 1e-12;

}  // namespace glc::test
