// Small Scenes built in code for the backend tests, independent of the case loader: a lit
// sphere with every lighting feature on, and a quad whose colour is one closed-form value.
#pragma once

#include <cmath>
#include <numbers>

#include "scene/scene.h"

namespace glc::testing {

// A unit sphere as GL_TRIANGLES, normals = positions, in front of an orthographic camera.
inline Draw sphere_draw(int slices, int stacks) {
  Draw d;
  d.primitive = Primitive::triangles;
  auto point = [&](int i, int j) {
    const double theta = std::numbers::pi * j / stacks, phi = 2 * std::numbers::pi * i / slices;
    const glm::dvec3 p(std::sin(theta) * std::cos(phi), std::cos(theta),
                       std::sin(theta) * std::sin(phi));
    return Vertex{glm::dvec4(p, 1.0), p, Rgba(0.9, 0.7, 0.5, 1)};
  };
  for (int j = 0; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      const Vertex a = point(i, j), b = point(i + 1, j), c = point(i + 1, j + 1),
                   e = point(i, j + 1);
      d.vertices.insert(d.vertices.end(), {a, b, c, a, c, e});
    }
  d.projection = glm::dmat4(1.0);
  d.projection[0][0] = d.projection[1][1] = 1 / 1.2;  // ortho [-1.2, 1.2]^2, near/far -1.2..1.2
  d.projection[2][2] = -1 / 1.2;
  return d;
}

// Every feature of the equation at once: 8 lights (directional, positional, attenuated, spot),
// local viewer, two-sided, separate specular, colour material on the diffuse term.
inline Scene lit_sphere_scene(int size = 32) {
  Scene s;
  s.width = s.height = size;
  Draw d = sphere_draw(16, 8);
  FixedFunctionState& st = d.state;
  st.enable.lighting = st.enable.depth_test = st.enable.normalize = true;
  st.enable.color_material = true;
  st.color_material.mode = ColorMaterialMode::diffuse;
  st.light_model.local_viewer = st.light_model.two_side = true;
  st.light_model.color_control = ColorControl::separate_specular_color;
  st.front_material.specular = {0.6, 0.6, 0.6, 1};
  st.front_material.shininess = 24;
  for (int i = 0; i < kMaxLights; ++i) {
    Light& l = st.lights[i];
    l.enabled = true;
    const double a = 2 * std::numbers::pi * i / kMaxLights;
    l.diffuse = {0.15 + 0.1 * (i % 3), 0.1 + 0.05 * i, 0.3 - 0.03 * i, 1};
    l.specular = {0.2, 0.2, 0.25, 1};
    l.ambient = {0.02, 0.02, 0.02, 1};
    l.position = {2 * std::cos(a), 2 * std::sin(a), 2.5, i % 2 == 0 ? 1.0 : 0.0};
    if (i % 4 == 0) l.quadratic_attenuation = 0.05 * i + 0.02, l.linear_attenuation = 0.1;
    if (i == 2 || i == 4) {
      l.spot_direction = -glm::dvec3(l.position);
      l.spot_cutoff = 25 + 5 * i;
      l.spot_exponent = 8;
    }
  }
  s.draws.push_back(d);
  return s;
}

// A square of side 2 facing +z (or, wound clockwise, facing away) under one directional light
// from `light`, with the given diffuse material: one colour everywhere (spec 2.14.1).
inline Scene quad_scene(glm::dvec3 light, Rgba diffuse, bool wound_clockwise = false) {
  Scene s;
  s.width = s.height = 16;
  Draw d;
  d.primitive = Primitive::triangle_strip;
  const double x[4] = {-1, 1, -1, 1}, y[4] = {-1, -1, 1, 1};
  for (int i = 0; i < 4; ++i) {
    const int k = wound_clockwise ? (i ^ 1) : i;
    d.vertices.push_back(Vertex{{x[k], y[k], 0, 1}, {0, 0, 1}, {1, 1, 1, 1}});
  }
  d.state.enable.lighting = true;
  d.state.lights[0].enabled = true;
  d.state.lights[0].position = glm::dvec4(light, 0);
  d.state.front_material.diffuse = diffuse;
  d.state.back_material.diffuse = diffuse;
  s.draws.push_back(d);
  return s;
}

}  // namespace glc::testing
