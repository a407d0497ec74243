// The scenes of `glconform bench --sweep`: a sphere, a torus and a square (the plane), each a
// built-in mesh of harness/case/meshes.h at a tessellation N, paired with the ideal surface that
// mesh approximates (ground_truth/analytic_surface.h), so that every shading method at every
// tessellation is measured against the same surface. A close point light and a spot put the
// highlights in the middle of polygons, where per-vertex lighting misses them.
//
// Tessellation N is the mesh's slices: the sphere has N slices and N/2 stacks (gluSphere's usual
// 2:1), the torus N rings around z and N/2 sides around the tube, the square an N/4 x N/4 grid
// (at least 1).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "ground_truth/analytic_surface.h"

namespace glc {

struct SweepScene {
  std::string_view name;  // "sphere", "torus", "plane"
  AnalyticSurface surface;
  // The case text at tessellation `slices`, flat or smooth shade_model, `size` pixels square.
  std::string (*case_yaml)(int slices, bool flat, int size) = nullptr;
};

const std::vector<SweepScene>& sweep_scenes();

// The names, comma separated, for messages.
std::string sweep_scene_list();

// Throws std::invalid_argument for an unknown name.
const SweepScene& sweep_scene(std::string_view name);

}  // namespace glc
