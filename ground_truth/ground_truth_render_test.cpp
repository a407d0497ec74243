// The ground truth against hand-derived colours: a unit sphere and a torus seen along -z in an
// orthographic volume of half-width 1.25 on 65 x 65 pixels (pixel 32 is the centre, a pixel is
// 2.5/65 object units), lit by light 0 as GL defaults it (directional along +z, diffuse and
// specular 1) with the default material: c = a_cm a_cs + d_cm (n . VP) = 0.04 + 0.8 n_z.
#include "ground_truth/ground_truth_render.h"

#include <cmath>

#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "scene/spec_check_test.h"

namespace glc {
namespace {

Scene lit_scene() {
  Scene scene;
  scene.width = scene.height = 65;
  Draw d;
  d.projection = glm::ortho(-1.25, 1.25, -1.25, 1.25, -2.0, 2.0);
  d.state.enable.lighting = true;
  d.state.lights[0].enabled = true;
  d.state.enable.depth_test = true;
  scene.draws.push_back(d);
  return scene;
}

TEST_CASE("the ground truth lights the exact sphere at each pixel centre") {
  const Scene scene = lit_scene();
  const AnalyticSurface sphere{AnalyticSurface::Kind::sphere, 1, 1, 0.25, 2};
  const GroundTruth t = render_ground_truth(scene, scene.draws[0], sphere);
  // Centre: n = (0, 0, 1), n . VP = 1: 0.04 + 0.8 = 0.84 -> 214.2 -> 214.
  GLC_CHECK_VALUE(t.image.pixel(32, 32)[0], 214, 0, "2.14.1, sphere centre, n.VP = 1");
  // Pixel (32, 48): y = 1.25 (2 * 48.5 / 65 - 1) = 0.61538, n_z = sqrt(1 - y^2) = 0.78823:
  // 0.04 + 0.8 * 0.78823 = 0.67058 -> 171.0 -> 171 (an interpolated normal would not give this).
  GLC_CHECK_VALUE(t.colors[t.image.index(32, 48)][0], 0.67058, 1e-5, "2.14.1, exact normal");
  GLC_CHECK_VALUE(t.image.pixel(32, 48)[0], 171, 0, "2.14.1, exact normal");
  // Corner: y = x = -1.2115, radius 1.713 > 1: not covered, the clear colour.
  CHECK(t.covered[t.image.index(0, 0)] == 0);
  CHECK(t.image.pixel(0, 0)[3] == 0);
  // The covered area is the disc's, pi / (2.5/65)^2 = 2124 pixels, to within its rim.
  long covered = 0;
  for (std::uint8_t c : t.covered) covered += c;
  CHECK(std::abs(covered - 2124) < 2 * 3.1416 * 26);
}

TEST_CASE("the ground truth finds the torus's tube and its hole") {
  const Scene scene = lit_scene();
  const AnalyticSurface torus{AnalyticSurface::Kind::torus, 1, 1, 0.4, 2};
  const GroundTruth t = render_ground_truth(scene, scene.draws[0], torus);
  // Pixel 58: x = 1.25 (2 * 58.5 / 65 - 1) = 1.0, the top of the tube, n = (0, 0, 1): 214.
  GLC_CHECK_VALUE(t.image.pixel(58, 32)[0], 214, 0, "2.14.1, torus top, n.VP = 1");
  // Pixel 50: x = 1.25 (2 * 50.5 / 65 - 1) = 0.69231, 0.30769 from the centre line: n_z =
  // sqrt(0.16 - 0.30769^2) / 0.4 = 0.63897: 0.04 + 0.8 * 0.63897 = 0.55118.
  GLC_CHECK_VALUE(t.colors[t.image.index(50, 32)][0], 0.55118, 1e-5, "2.14.1, tube normal");
  CHECK(t.covered[t.image.index(32, 32)] == 0);  // the hole: radius 0 < R - r = 0.6
}

TEST_CASE("the ground truth sees the square's side facing the light, both ways round") {
  Scene scene = lit_scene();
  const AnalyticSurface square{AnalyticSurface::Kind::square, 1, 1, 0.25, 2};
  // Tilted 60 degrees about x: n = (0, -sin 60, cos 60) in eye space, n . VP = 0.5: 0.44 -> 112.
  scene.draws[0].modelview = glm::rotate(glm::dmat4(1.0), glm::radians(60.0), {1.0, 0.0, 0.0});
  const GroundTruth t = render_ground_truth(scene, scene.draws[0], square);
  GLC_CHECK_VALUE(t.image.pixel(32, 32)[0], 112, 0, "2.14.1, n.VP = cos 60");
  // The square's projected height is 2 cos 60 = 1: rows with |y| > 0.5 are not covered.
  CHECK(t.covered[t.image.index(32, 60)] == 0);
  CHECK(t.covered[t.image.index(60, 32)] == 0);  // |x| = 1.08 > 1
}

}  // namespace
}  // namespace glc
