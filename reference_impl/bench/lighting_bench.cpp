// Lighting 1,000,000 vertices with 1 light and with 8 (not a test: run it by hand). The
// evaluator is specialised on the draw's features, so the cost should follow the number of
// enabled lights and disabled lights should cost nothing. Prints Catch2's timings and then the
// 1-light / 8-light ratio from the medians of repeated runs.
#define CATCH_CONFIG_RUNNER
#define CATCH_CONFIG_ENABLE_BENCHMARKING
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "reference_impl/lighting.h"

namespace glc {
namespace {

constexpr int kVertices = 1'000'000;

template <typename Real>
struct Workload {
  std::vector<RVec4<Real>> positions;
  std::vector<RVec3<Real>> normals;
  RVec4<Real> color{1, 1, 1, 1};
};

template <typename Real>
Workload<Real> sphere_like_vertices() {
  std::mt19937 rng(1);
  std::normal_distribution<double> g;
  Workload<Real> w;
  w.positions.reserve(kVertices);
  w.normals.reserve(kVertices);
  for (int i = 0; i < kVertices; ++i) {
    const glm::dvec3 n = glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
    w.normals.emplace_back(n);
    w.positions.emplace_back(glm::dvec4(n + glm::dvec3(0, 0, -5), 1));
  }
  return w;
}

// A typical lit scene: positional lights with specular, shininess 32.
Draw lit_draw(int lights) {
  Draw d;
  d.state.enable.lighting = true;
  d.state.front_material.specular = {0.5, 0.5, 0.5, 1};
  d.state.front_material.shininess = 32;
  for (int i = 0; i < lights; ++i) {
    Light& l = d.state.lights[i];
    l.enabled = true;
    l.diffuse = l.specular = {0.2, 0.2, 0.2, 1};
    l.position = {i - 4.0, 3.0, 2.0, 1.0};
  }
  return d;
}

template <typename Real>
double light_all(const DrawSetup<Real>& setup, const Workload<Real>& w) {
  Real sum = 0;
  for (int i = 0; i < kVertices; ++i)
    sum += light(setup, w.positions[i], w.normals[i], w.color).front_primary.g;
  return static_cast<double>(sum);
}

template <typename Real>
double median_seconds(const Draw& d, const Workload<Real>& w, int runs) {
  const DrawSetup<Real> setup = make_draw_setup<Real>(d);
  std::vector<double> seconds;
  volatile double sink = 0;
  for (int r = 0; r < runs; ++r) {
    const auto start = std::chrono::steady_clock::now();
    sink = sink + light_all(setup, w);
    seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(seconds.begin(), seconds.end());
  return seconds[seconds.size() / 2];
}

template <typename Real>
void report_ratio(const char* precision) {
  const Workload<Real> w = sphere_like_vertices<Real>();
  const double one = median_seconds(lit_draw(1), w, 7);
  const double eight = median_seconds(lit_draw(8), w, 7);
  std::printf("%s: 1 light %.1f ms, 8 lights %.1f ms per 1,000,000 vertices; 1/8 ratio %.3f\n",
              precision, one * 1e3, eight * 1e3, one / eight);
}

TEST_CASE("lighting 1,000,000 vertices", "[bench]") {
  const Workload<double> w = sphere_like_vertices<double>();
  const Workload<float> wf = sphere_like_vertices<float>();
  Draw one_of_eight = lit_draw(8);
  for (int i = 1; i < kMaxLights; ++i) one_of_eight.state.lights[i].enabled = false;
  const DrawSetup<double> one = make_draw_setup<double>(lit_draw(1));
  const DrawSetup<double> eight = make_draw_setup<double>(lit_draw(8));
  const DrawSetup<double> seven_disabled = make_draw_setup<double>(one_of_eight);
  const DrawSetup<float> one_f = make_draw_setup<float>(lit_draw(1));
  const DrawSetup<float> eight_f = make_draw_setup<float>(lit_draw(8));
  BENCHMARK("double, 1 light") {
    return light_all(one, w);
  };
  BENCHMARK("double, 1 light enabled of 8 configured") {
    return light_all(seven_disabled, w);
  };
  BENCHMARK("double, 8 lights") {
    return light_all(eight, w);
  };
  BENCHMARK("float, 1 light") {
    return light_all(one_f, wf);
  };
  BENCHMARK("float, 8 lights") {
    return light_all(eight_f, wf);
  };
}

}  // namespace
}  // namespace glc

int main(int argc, char* argv[]) {
  Catch::Session session;
  session.configData().benchmarkSamples = 10;
  if (const int rc = session.applyCommandLine(argc, argv); rc != 0) return rc;
  const int failures = session.run();
  glc::report_ratio<double>("double");
  glc::report_ratio<float>("float");
  return failures;
}
