#include "harness/bench/bench_cases.h"

#include "harness/report/atomic_file.h"

namespace glc {
namespace {

// Each text starts with a newline so that its first line fits the source's width; the newline
// is dropped when the file is written.

constexpr std::string_view kOneLight = R"(
# One positional light with a highlight on a sphere: the cheapest lit scene of the sweep.
description: One positional light with specular on a 32x16 sphere.
size: [256, 256]
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - {index: 0, position: [2, 2, 3, 1]}
material:
  diffuse: [0.2, 0.3, 0.8, 1]
  specular: [1, 1, 1, 1]
  shininess: 32
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
)";

constexpr std::string_view kEightLights = R"(
# All eight lights, positional, each with diffuse and specular, on the same sphere: eight
# times the per-vertex (or per-fragment) lighting work of bench/one_light.
description: Eight coloured positional lights with specular on a 32x16 sphere.
size: [256, 256]
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - {index: 0, diffuse: [0.3, 0, 0, 1], specular: [0.3, 0.3, 0.3, 1], position: [3, 0, 2, 1]}
  - {index: 1, diffuse: [0, 0.3, 0, 1], specular: [0.3, 0.3, 0.3, 1], position: [2, 2, 2, 1]}
  - {index: 2, diffuse: [0, 0, 0.3, 1], specular: [0.3, 0.3, 0.3, 1], position: [0, 3, 2, 1]}
  - {index: 3, diffuse: [0.3, 0.3, 0, 1], specular: [0.3, 0.3, 0.3, 1], position: [-2, 2, 2, 1]}
  - {index: 4, diffuse: [0.3, 0, 0.3, 1], specular: [0.3, 0.3, 0.3, 1], position: [-3, 0, 2, 1]}
  - {index: 5, diffuse: [0, 0.3, 0.3, 1], specular: [0.3, 0.3, 0.3, 1], position: [-2, -2, 2, 1]}
  - {index: 6, diffuse: [0.2, 0.2, 0.2, 1], specular: [0.3, 0.3, 0.3, 1], position: [0, -3, 2, 1]}
  - {index: 7, diffuse: [0.2, 0.2, 0.2, 1], specular: [0.3, 0.3, 0.3, 1], position: [2, -2, 2, 1]}
material:
  specular: [1, 1, 1, 1]
  shininess: 32
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
)";

constexpr std::string_view kSpotAttenuation = R"(
# A spotlight with a soft edge (exponent 10) and constant, linear and quadratic attenuation over
# a tilted 32x32 grid: the spot and attenuation terms of spec 2.14.1 on every vertex.
description: An attenuated spotlight with exponent 10 and cutoff 35 on a tilted 32x32 grid.
size: [256, 256]
projection:
  perspective: {fovy: 40, near: 1, far: 20}
view:
  look_at: {eye: [0, 1.5, 4], center: [0, 0, 0]}
lights:
  - index: 0
    position: [0, 1.5, 1.5, 1]
    spot_direction: [0, -1, -1]
    spot_cutoff: 35
    spot_exponent: 10
    constant_attenuation: 0.5
    linear_attenuation: 0.2
    quadratic_attenuation: 0.1
material:
  specular: [0.6, 0.6, 0.6, 1]
  shininess: 16
enable: [lighting, depth_test]
draws:
  - mesh: {grid: {n: 32, size: 3}}
    transform:
      - rotate: {angle: -90, axis: [1, 0, 0]}
)";

constexpr std::string_view kPhongSphere = R"(
# A tight highlight (shininess 64) that per-vertex lighting smears across the sphere's cells and
# per-fragment (Phong) shading keeps round: the case where shading per fragment pays for itself.
description: A sphere with a tight highlight, for per-fragment Phong shading.
size: [256, 256]
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    position: [0.4665, 0.483, 0.741, 0]
material:
  diffuse: [0.2, 0.3, 0.8, 1]
  specular: [1, 1, 1, 1]
  shininess: 64
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    transform:
      - rotate: {angle: -90, axis: [1, 0, 0]}
)";

}  // namespace

const std::vector<BuiltinBenchCase>& builtin_bench_cases() {
  static const std::vector<BuiltinBenchCase> cases = {
      {"bench/one_light", kOneLight},
      {"bench/eight_lights", kEightLights},
      {"bench/spot_attenuation", kSpotAttenuation},
      {"bench/phong_sphere", kPhongSphere},
  };
  return cases;
}

std::vector<std::string> write_builtin_bench_cases(const std::string& root) {
  std::vector<std::string> paths;
  for (const BuiltinBenchCase& c : builtin_bench_cases()) {
    const std::string path = root + "/" + std::string(c.name) + ".yaml";
    write_file_atomically(path, std::string(c.yaml.substr(1)));
    paths.push_back(path);
  }
  return paths;
}

}  // namespace glc
