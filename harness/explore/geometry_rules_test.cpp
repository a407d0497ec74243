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

TEST_CASE("a face in the near clip plane is left open, one just inside it is judged") {
  // Ortho near 1, far 26 and a face at z_eye = -1: z_c = -w_c in exact arithmetic.
  Scene s = quad_scene(0.5, ShadeModel::flat);
  s.draws[0].projection = glm::dmat4(1.0);
  s.draws[0].projection[2][2] = -2.0 / 25;
  s.draws[0].projection[3][2] = -27.0 / 25;
  for (Vertex& v : s.draws[0].vertices) v.position.z = -1;
  CHECK(open_polygon_reason(s).find("clip plane") != std::string::npos);
  for (Vertex& v : s.draws[0].vertices) v.position.z = -1.01;
  CHECK(open_polygon_reason(s).empty());
  // One vertex in the plane and the others inside: the face is clipped at most along an edge.
  s.draws[0].vertices[0].position.z = -1;
  CHECK(open_polygon_reason(s).empty());
}

}  // namespace
}  // namespace glc
