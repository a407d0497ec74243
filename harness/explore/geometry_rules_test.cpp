// Which scenes explore sets aside because the spec leaves their picture open (geometry_rules.h).
#include "harness/explore/geometry_rules.h"

#include <catch2/catch.hpp>

namespace glc {
namespace {

Scene quad_scene(double top_y, ShadeModel shade) {
  Scene scene;
  scene.width = scene.height = 16;
  Draw d;
  d.primitive = Primitive::quads;
  d.state.shade_model = shade;
  for (const glm::dvec4 p : {glm::dvec4(-0.5, -0.5, 0, 1), glm::dvec4(0.5, -0.5, 0, 1),
                             glm::dvec4(0.5, top_y, 0, 1), glm::dvec4(-0.5, top_y, 0, 1)}) {
    Vertex v;
    v.position = p;
    d.vertices.push_back(v);
  }
  scene.draws.push_back(d);
  return scene;
}

TEST_CASE("a clipped smooth quad is left open, a whole one or a flat one is judged") {
  CHECK(open_polygon_reason(quad_scene(0.5, ShadeModel::smooth)).empty());
  CHECK(open_polygon_reason(quad_scene(1.5, ShadeModel::smooth)).find("clipped") !=
        std::string::npos);
  // Flat shading gives every fragment the provoking vertex's colour: no split can matter.
  CHECK(open_polygon_reason(quad_scene(1.5, ShadeModel::flat)).empty());
}

TEST_CASE("a non-convex quad is left open") {
  Scene s = quad_scene(0.5, ShadeModel::smooth);
  s.draws[0].vertices[2].position = {-0.4, -0.4, 0, 1};  // folds into the quad
  CHECK(open_polygon_reason(s).find("not convex") != std::string::npos);
}

}  // namespace
}  // namespace glc
