// The Scene: the one contract between the case loader and every backend (see docs/architecture.md).
// Plain data, complete and explicit: after loading, no backend consults YAML or defaults.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/features.h"
#include "scene/state.h"

namespace glc {

// glBegin modes that make polygons (spec 2.6.1).
enum class Primitive { triangles, triangle_strip, triangle_fan, quads, quad_strip, polygon };

// One vertex as glColor/glNormal/glVertex left it: the current normal and colour already carried
// over from earlier vertices by the loader, as GL's current values are (spec 2.7).
struct Vertex {
  glm::dvec4 position{0, 0, 0, 1};  // object coordinates
  glm::dvec3 normal{0, 0, 1};       // current normal, default (0,0,1) (spec table 6.5)
  Rgba color{1, 1, 1, 1};           // current colour, default (1,1,1,1) (spec table 6.5)
};

// One glBegin/glEnd with the matrices and state current at the time.
struct Draw {
  Primitive primitive = Primitive::triangles;
  std::vector<Vertex> vertices;
  glm::dmat4 modelview{1.0};   // eye_from_object
  glm::dmat4 projection{1.0};  // clip_from_eye
  FixedFunctionState state;
  // The specular term the draw is to be lit with: GL's half vector unless a case asks for the
  // reflection form of the courses (state.h). Outside the GL state, since no GL call sets it.
  SpecularModel specular_model = SpecularModel::half_vector;

  Features features() const;
};

struct Scene {
  std::string name;  // the case name (path under cases/ without .yaml); empty for ad-hoc scenes
  int width = 128;
  int height = 128;
  Rgba clear_color{0, 0, 0, 0};  // COLOR_CLEAR_VALUE, spec table 6.21 (glClearColor)
  double clear_depth = 1.0;
  // glDepthRange (spec 2.11.1); the viewport is always the whole framebuffer.
  double depth_range_near = 0.0;
  double depth_range_far = 1.0;
  std::vector<Draw> draws;

  // The union of every draw's features.
  Features features() const;
};

}  // namespace glc
