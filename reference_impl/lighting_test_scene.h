// Helpers for the lighting and vertex-stage tests: a draw whose every lighting term starts at
// zero, so that a test switches on only the term it is about, and checks that print the
// hand-derived value, the computed value and the spec section on failure.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>
#include <glm/glm.hpp>

#include "reference_impl/lighting.h"

namespace glc::test {

// Lighting on, light 0 enabled and directional along +z (the eye's default), every colour of
// the lights, materials and light model zero, so each test states the terms it uses.
inline Draw dark_draw() {
  Draw d;
  FixedFunctionState& s = d.state;
  s.enable.lighting = true;
  s.light_model.ambient = {0, 0, 0, 1};
  for (Light& l : s.lights) {
    l.ambient = l.diffuse = l.specular = {0, 0, 0, 1};
  }
  s.lights[0].enabled = true;
  for (Material* m : {&s.front_material, &s.back_material}) {
    m->ambient = m->diffuse = m->specular = m->emission = {0, 0, 0, 1};
  }
  return d;
}

template <typename Real = double>
LitColors<Real> light_vertex(const Draw& draw, glm::dvec3 eye_position, glm::dvec3 eye_normal,
                             Rgba color = {1, 1, 1, 1}) {
  const DrawSetup<Real> setup = make_draw_setup<Real>(draw);
  return light(setup, RVec4<Real>(glm::dvec4(eye_position, 1.0)), RVec3<Real>(eye_normal),
               RVec4<Real>(color));
}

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
