#include "harness/bench/sweep_scenes.h"

#include <algorithm>
#include <stdexcept>

namespace glc {
namespace {

// Both lights in eye coordinates (`space: eye`), so the light does not move with the view. Light
// 0 is a white point light close to the surface (its highlight is small and sits inside
// polygons at every tessellation the sweep uses); light 1 a warm spot with a soft edge
// (exponent 8, cutoff 25) grazing one side.
constexpr std::string_view kLights = R"(lights:
  - {index: 0, space: eye, position: [0.55, 0.7, 2.6, 1], diffuse: [0.8, 0.8, 0.8, 1],
     specular: [1, 1, 1, 1], constant_attenuation: 1, linear_attenuation: 0.05}
  - {index: 1, space: eye, position: [-2.2, -0.6, 2.2, 1], spot_direction: [0.62, 0.16, -1],
     spot_cutoff: 25, spot_exponent: 8, diffuse: [0.9, 0.6, 0.3, 1], specular: [0.9, 0.8, 0.6, 1]}
material:
  diffuse: [0.25, 0.35, 0.8, 1]
  specular: [0.9, 0.9, 0.9, 1]
  shininess: 60
enable: [lighting, depth_test]
)";

std::string head(std::string_view description, int size, bool flat) {
  return "description: " + std::string(description) + "\nsize: [" + std::to_string(size) + ", " +
         std::to_string(size) + "]\nprojection:\n  perspective: {fovy: 36, near: 1, far: 10}\n" +
         "view:\n  look_at: {eye: [0, 0, 4], center: [0, 0, 0]}\n" + std::string(kLights) +
         "shade_model: " + (flat ? "flat" : "smooth") + "\n";
}

std::string sphere_yaml(int slices, bool flat, int size) {
  const std::string n = std::to_string(slices), stacks = std::to_string(std::max(2, slices / 2));
  return head("Sweep sphere, " + n + " slices", size, flat) +
         "draws:\n  - mesh: {sphere: {radius: 1, slices: " + n + ", stacks: " + stacks +
         "}}\n    transform:\n      - rotate: {angle: -90, axis: [1, 0, 0]}\n";
}

std::string torus_yaml(int slices, bool flat, int size) {
  const std::string n = std::to_string(slices), sides = std::to_string(std::max(3, slices / 2));
  return head("Sweep torus, " + n + " rings", size, flat) +
         "draws:\n  - mesh: {torus: {major_radius: 1, minor_radius: 0.4, sides: " + sides +
         ", rings: " + n + "}}\n    transform:\n      - rotate: {angle: -55, axis: [1, 0, 0]}\n";
}

std::string plane_yaml(int slices, bool flat, int size) {
  const std::string n = std::to_string(std::max(1, slices / 4));
  return head("Sweep plane, " + n + " x " + n + " grid", size, flat) +
         "draws:\n  - mesh: {grid: {n: " + n + ", size: 3}}\n    transform:\n" +
         "      - rotate: {angle: -60, axis: [1, 0, 0]}\n";
}

}  // namespace

const std::vector<SweepScene>& sweep_scenes() {
  static const std::vector<SweepScene> scenes = {
      {"sphere", {AnalyticSurface::Kind::sphere, 1, 1, 0.25, 2}, sphere_yaml},
      {"torus", {AnalyticSurface::Kind::torus, 1, 1, 0.4, 2}, torus_yaml},
      {"plane", {AnalyticSurface::Kind::square, 1, 1, 0.25, 3}, plane_yaml},
  };
  return scenes;
}

std::string sweep_scene_list() {
  std::string list;
  for (const SweepScene& s : sweep_scenes())
    list += (list.empty() ? "" : ", ") + std::string(s.name);
  return list;
}

const SweepScene& sweep_scene(std::string_view name) {
  for (const SweepScene& s : sweep_scenes())
    if (s.name == name) return s;
  throw std::invalid_argument("unknown sweep scene '" + std::string(name) +
                              "' (known: " + sweep_scene_list() + ")");
}

}  // namespace glc
