// The spotlight factor spot_i of spec 2.14.1, observed through the ambient term so that nothing
// else varies: light ambient and material ambient are white, att_i = 1, so c = spot_i.
#include <cmath>

#include <catch2/catch.hpp>

#include "reference_impl/lighting_test_scene.h"

namespace glc {
namespace {

using test::kExact;

// A spotlight at (0, 0, 5) pointing down -z at the z = 0 plane.
Draw spot_draw(double cutoff, double exponent) {
  Draw d = test::dark_draw();
  Light& l = d.state.lights[0];
  l.ambient = {1, 1, 1, 1};
  l.position = {0, 0, 5, 1};
  l.spot_direction = {0, 0, -1};
  l.spot_cutoff = cutoff;
  l.spot_exponent = exponent;
  d.state.front_material.ambient = {1, 1, 1, 1};
  return d;
}

double spot_at(const Draw& d, glm::dvec3 vertex, bool* undefined = nullptr) {
  const LitColors<double> lit = test::light_vertex(d, vertex, {0, 0, 1});
  if (undefined) *undefined = lit.undefined;
  return lit.front_primary.r;
}

TEST_CASE("spot: inside and outside the cone", "[lighting][spot]") {
  // Vertex (5, 0, 0): P_pli V = (1, 0, -1)/sqrt 2, 45 degrees off the axis, dot = 1/sqrt 2.
  GLC_CHECK_VALUE(spot_at(spot_draw(30, 0), {5, 0, 0}), 0.0, 0.0, "2.14.1 outside: spot = 0");
  GLC_CHECK_VALUE(spot_at(spot_draw(60, 0), {5, 0, 0}), 1.0, kExact,
                  "2.14.1 inside, exponent 0: spot = 1");
  GLC_CHECK_VALUE(spot_at(spot_draw(60, 2), {5, 0, 0}), 0.5, kExact, "2.14.1 (1/sqrt 2)^2 = 0.5");
  GLC_CHECK_VALUE(spot_at(spot_draw(60, 128), {5, 0, 0}), std::ldexp(1.0, -64), 1e-30,
                  "2.14.1 (1/sqrt 2)^128 = 2^-64");
}

TEST_CASE("spot: exponent 0 and 128 on the axis", "[lighting][spot]") {
  // On the axis P_pli V . s_dli = 1, and 1^e = 1 for any exponent.
  GLC_CHECK_VALUE(spot_at(spot_draw(10, 0), {0, 0, 0}), 1.0, kExact, "2.14.1");
  GLC_CHECK_VALUE(spot_at(spot_draw(10, 128), {0, 0, 0}), 1.0, kExact, "2.14.1");
}

TEST_CASE("spot: cutoff 0 lights exactly the axis", "[lighting][spot]") {
  // cos 0 = 1 and the test is >= (spec 2.14.1), so the vertex on the axis is inside. Mesa 22.3
  // compares strictly (ffvertex_prog.c, SLT) and leaves it dark: measured 0 where this is 255.
  GLC_CHECK_VALUE(spot_at(spot_draw(0, 0), {0, 0, 0}), 1.0, 0.0, "2.14.1 on the edge: inside");
  GLC_CHECK_VALUE(spot_at(spot_draw(0, 0), {0.001, 0, 0}), 0.0, 0.0, "2.14.1 off the axis");
}

TEST_CASE("spot: a tie on the edge is decided only where every float GL meets it",
          "[lighting][spot]") {
  // Axis-aligned unit vectors meet cos 0 = 1 exactly in any binary arithmetic: the spec's >=
  // decides, inside. (0.6, 0, 0.8) . (0.6, 0, 0.8) is 1 in double and, from the components
  // rounded to float, in float too, but 0.6 and 0.8 are no floats: a GL that computed them in
  // float from a rotation may land a rounding either side, so the vertex is undefined.
  const RVec3<double> axis(0, 0, -1), tilted(0.6, 0, 0.8);
  CHECK(glm::dot(tilted, tilted) == 1.0);
  CHECK_FALSE(spot_edge_uncertain(1.0, 1.0, axis, axis));
  CHECK(spot_edge_uncertain(1.0, 1.0, tilted, tilted));
  CHECK(spot_edge_uncertain(1.0 - 1e-6, 1.0, axis, axis));  // within 1e-5, not on it
  CHECK_FALSE(spot_edge_uncertain(1.0 - 1e-4, 1.0, axis, axis));
}

TEST_CASE("spot: cutoff 90 is a half space, its edge inside", "[lighting][spot]") {
  // Vertex (5, 0, 5) is level with the light: P_pli V = (1, 0, 0), dot 0 = cos 90, inside; with
  // exponent 0 the factor is 0^0, undefined in the spec, taken as 1 and flagged.
  bool undefined = false;
  GLC_CHECK_VALUE(spot_at(spot_draw(90, 0), {5, 0, 5}, &undefined), 1.0, 0.0,
                  "2.14.1 edge of the cone (0^0 := 1)");
  CHECK(undefined);
  GLC_CHECK_VALUE(spot_at(spot_draw(90, 0), {5, 0, 4.99}, &undefined), 1.0, 0.0,
                  "2.14.1 below the light: inside");
  CHECK_FALSE(undefined);
  GLC_CHECK_VALUE(spot_at(spot_draw(90, 0), {5, 0, 5.01}), 0.0, 0.0,
                  "2.14.1 above the light: outside");
}

TEST_CASE("spot: cutoff 180 means no spotlight", "[lighting][spot]") {
  // spot_i = 1 when c_rli = 180, even straight behind the light.
  GLC_CHECK_VALUE(spot_at(spot_draw(180, 128), {0, 0, 10}), 1.0, 0.0, "2.14.1 c_rli = 180");
  GLC_CHECK_VALUE(spot_at(spot_draw(180, 128), {5, 0, 0}), 1.0, 0.0, "2.14.1 c_rli = 180");
}

TEST_CASE("spot: the comparison with cos(cutoff) includes equality", "[lighting][spot]") {
  // The spec's condition is P_pli V . s_dli >= cos(c_rli); a strict comparison would drop the
  // edge. Checked on the factor itself, where the dot product can equal the cosine exactly.
  bool undefined = false;
  const double c = cos_degrees(60);
  GLC_CHECK_VALUE(spot_factor(c, c, 1.0, undefined), c, 0.0, "2.14.1 >= cos(c_rli)");
  GLC_CHECK_VALUE(spot_factor(std::nextafter(c, 0.0), c, 1.0, undefined), 0.0, 0.0,
                  "2.14.1 < cos(c_rli)");
  const float cf = static_cast<float>(c);
  GLC_CHECK_VALUE(spot_factor(cf, cf, 1.0f, undefined), cf, 0.0, "2.14.1 (float)");
  CHECK_FALSE(undefined);
}

TEST_CASE("cos_degrees is exact where the cutoff tests equality", "[lighting][spot]") {
  CHECK(cos_degrees(0) == 1.0);
  CHECK(cos_degrees(90) == 0.0);
  CHECK(cos_degrees(180) == -1.0);
  GLC_CHECK_VALUE(cos_degrees(60), 0.5, 1e-15, "cos 60");
}

TEST_CASE("spot: a directional light can be a spotlight", "[lighting][spot]") {
  // Spec 2.14.1 defines spot_i for any light; for w = 0, P_pli V = -VP_pli (the P1P2 rule for
  // a point at infinity). Light along +z: P_pli V = (0, 0, -1). Spot direction (0, 1, -1)
  // normalizes to 45 degrees from it, so P_pli V . s_dli = 1/sqrt 2.
  Draw d = test::dark_draw();
  Light& l = d.state.lights[0];
  l.diffuse = {1, 1, 1, 1};
  l.position = {0, 0, 1, 0};
  l.spot_direction = {0, 1, -1};
  l.spot_exponent = 2;
  d.state.front_material.diffuse = {1, 1, 1, 1};
  for (double cutoff : {60.0, 30.0}) {
    INFO("cutoff " << cutoff);
    l.spot_cutoff = cutoff;
    const double expected = cutoff == 60 ? 0.5 : 0.0;  // (1/sqrt 2)^2 inside, 0 outside
    GLC_CHECK_COLOR(test::light_vertex(d, {0, 0, 0}, {0, 0, 1}).front_primary,
                    Rgba(expected, expected, expected, 1), kExact, "2.14.1 spot_i for w = 0");
  }
  CHECK(d.features().spot_lights == 1);
  CHECK(d.features().positional_lights == 0);
}

TEST_CASE("spot and attenuation multiply", "[lighting][spot]") {
  // Vertex (5, 0, 0): distance 5 sqrt 2, k1 = 1: att = 1/(5 sqrt 2); spot exponent 2: 0.5.
  Draw d = spot_draw(60, 2);
  d.state.lights[0].linear_attenuation = 1;
  d.state.lights[0].constant_attenuation = 0;
  GLC_CHECK_VALUE(spot_at(d, {5, 0, 0}), 0.5 / (5 * std::sqrt(2.0)), kExact, "2.14.1 att_i spot_i");
}

}  // namespace
}  // namespace glc
