// Spec 2.1.1 guarantees floating-point magnitudes up to 2^32: a specular power beyond that has
// no value every GL computes, so the reference flags the colour undefined (lighting.h).
#include <catch2/catch.hpp>

#include "reference_impl/lighting_test_scene.h"

namespace glc {
namespace {

using test::dark_draw;
using test::light_vertex;

Draw shiny(double shininess) {
  Draw d = dark_draw();  // light 0 directional along +z: n . h = |n| for n along z
  d.state.light_model.ambient = {0.2, 0.2, 0.2, 1};
  d.state.front_material.ambient = {0.2, 0.2, 0.2, 1};
  d.state.front_material.shininess = shininess;
  return d;
}

TEST_CASE("a specular power beyond 2^32 is undefined, even with a zero specular colour") {
  // n = (0, 0, 1000): (n . h)^83 = 1e249, past 2^32 (a float GL overflows to infinity, and
  // infinity times the zero colour is NaN); the colour is the exact 0.04 but flagged.
  const LitColors<double> c = light_vertex(shiny(83), {0, 0, 0}, {0, 0, 1000});
  CHECK(c.undefined);
  GLC_CHECK_COLOR(c.front_primary, glm::dvec4(0.04, 0.04, 0.04, 1), 1e-12, "2.14.1");
  // (n . h)^3 = 1e9 < 2^32: defined. A unit normal: defined at any shininess.
  CHECK_FALSE(light_vertex(shiny(3), {0, 0, 0}, {0, 0, 1000}).undefined);
  CHECK_FALSE(light_vertex(shiny(128), {0, 0, 0}, {0, 0, 1}).undefined);
  // With a specular colour the long normal saturates the colour, also flagged.
  Draw lit = shiny(83);
  lit.state.lights[0].specular = lit.state.front_material.specular = {1, 1, 1, 1};
  CHECK(light_vertex(lit, {0, 0, 0}, {0, 0, 1000}).undefined);
}

}  // namespace
}  // namespace glc
