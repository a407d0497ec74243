// The sweep measures each shading against the ground truth of the same surface: at a fine
// tessellation per-fragment shading converges on the truth, per-vertex shading converges as the
// mesh is refined, and the front and the findings read the points as the plot and docs say.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <catch2/catch.hpp>

#include "harness/backends/catalog.h"
#include "harness/bench/sweep_findings.h"
#include "harness/bench/sweep_run.h"
#include "harness/bench/sweep_scenes.h"
#include "harness/case/load_case.h"
#include "harness/report/atomic_file.h"

namespace glc {
namespace {

struct Measured {
  TruthError error;
  long triangles = 0;
  double interior_max_lsb = 0;  // over pixels at least 3 pixels from the silhouette
};

Measured measure(std::string_view scene_name, int slices, const std::string& backend, int size) {
  const SweepScene& scene = sweep_scene(scene_name);
  const std::string root = std::string(GLC_BINARY_DIR) + "/sweep_test_cases";
  const std::string path =
      root + "/" + std::string(scene_name) + "_" + std::to_string(slices) + ".yaml";
  write_file_atomically(path, scene.case_yaml(slices, false, size));
  const LoadedCase c = load_case(path, root, backend_vocabulary());
  const GroundTruth truth = render_ground_truth(c.scene, c.scene.draws.front(), scene.surface);
  const RenderResult r = make_backend(backend)->render(c.scene);
  REQUIRE(r.image);
  const std::vector<std::uint8_t> covered = mesh_coverage(c.scene);
  Measured m{truth_error(truth, *r.image, covered), triangle_count(c.scene), 0};
  const Image& im = *r.image;
  constexpr int kRim = 3;
  for (int y = kRim; y < im.height - kRim; ++y)
    for (int x = kRim; x < im.width - kRim; ++x) {
      bool interior = true;
      for (int dy = -kRim; dy <= kRim; ++dy)
        for (int dx = -kRim; dx <= kRim; ++dx) {
          const std::size_t j = im.index(x + dx, y + dy);
          interior = interior && truth.covered[j] && covered[j];
        }
      if (!interior) continue;
      for (int k = 0; k < 3; ++k)
        m.interior_max_lsb =
            std::max(m.interior_max_lsb,
                     std::abs(im.pixel(x, y)[k] - 255 * truth.colors[im.index(x, y)][k]));
    }
  return m;
}

TEST_CASE("Phong shading of a 256-slice sphere is the ground truth but for rounding and the rim") {
  // At 256 slices a triangle's normals differ by pi/128 at most and its plane is within
  // 1 - cos(pi/256) = 7.5e-5 of the sphere: away from the silhouette the lighting equation at the
  // interpolated point and normal agrees with the exact one far below one 8-bit step, so each
  // pixel is the exact colour rounded, within 1 LSB, and the RMSE that of rounding alone,
  // sqrt(1/12) = 0.29 LSB. Near the rim the ray meets the chord plane up to 7.5e-5 / sin(angle)
  // away from the sphere, where the normal turns fastest: those pixels may be further off.
  const Measured m = measure("sphere", 256, "reference-phong", 96);
  INFO("rmse " << m.error.rmse_lsb << " max " << m.error.max_lsb << " at " << m.error.worst_x << ","
               << m.error.worst_y << ", interior max " << m.interior_max_lsb);
  CHECK(m.error.compared > 4000);
  CHECK(m.interior_max_lsb <= 1.0);
  CHECK(m.error.rmse_lsb < 0.35);
  CHECK(m.triangles == 256 * 128 * 2);
}

TEST_CASE("Gouraud shading's error against the ground truth falls as the sphere is refined") {
  const Measured coarse = measure("sphere", 8, "reference", 96);
  const Measured fine = measure("sphere", 64, "reference", 96);
  INFO("rmse at 8 slices " << coarse.error.rmse_lsb << ", at 64 " << fine.error.rmse_lsb);
  CHECK(coarse.error.rmse_lsb > 2 * fine.error.rmse_lsb);
  // The octagon's silhouette misses what the circle covers: counted apart, not as error.
  CHECK(coarse.error.silhouette_only > fine.error.silhouette_only);
}

SweepPoint point(std::string_view backend, std::string_view shading, int slices, double ms,
                 double rmse) {
  SweepPoint p;
  p.scene = "sphere";
  p.size = 64;
  p.slices = slices;
  p.method = {backend, shading, "double", shading == "flat"};
  p.wall = TimingSummary{ms / 1000, ms / 1000, ms / 1000};
  p.error.rmse_lsb = rmse;
  return p;
}

TEST_CASE("the Pareto front keeps the points no other point beats on both time and error") {
  const std::vector<SweepPoint> points = {
      point("reference", "gouraud", 8, 1, 9), point("reference", "gouraud", 64, 4, 2),
      point("reference-phong", "phong", 8, 2, 1), point("reference", "flat", 8, 3, 20)};
  std::vector<const SweepPoint*> all;
  for (const SweepPoint& p : points) all.push_back(&p);
  // Gouraud 64 is slower and less accurate than Phong 8; flat 8 too.
  CHECK(pareto_front(all) == std::vector<std::size_t>{0, 2});
}

TEST_CASE("the findings say how many slices Gouraud needs for Phong's error, at what time") {
  const std::vector<SweepPoint> points = {
      point("reference", "gouraud", 8, 1, 9), point("reference", "gouraud", 32, 2, 3),
      point("reference", "gouraud", 128, 6.2, 0.9), point("reference-phong", "phong", 8, 2, 1),
      point("reference-phong", "phong", 32, 4, 0.5)};
  const std::string f = sweep_findings(points);
  INFO(f);
  CHECK(f.find("sphere 64px, reference (double): Gouraud needs 128 slices to reach the RMSE "
               "Phong has at 8 (1.00 LSB), at 3.1x the time") != std::string::npos);
}

}  // namespace
}  // namespace glc
