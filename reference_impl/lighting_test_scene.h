// Helpers for the lighting and vertex-stage tests: a draw whose every lighting term starts at
// zero, so that a test switches on only the term it is about; the checks that print the
// hand-derived value, the computed value and the spec section are scene/spec_check_test.h.
#pragma once

#include <catch2/catch.hpp>
#include <glm/glm.hpp>

#include "reference_impl/lighting.h"
#include "scene/spec_check_test.h"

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

}  // namespace glc::test
