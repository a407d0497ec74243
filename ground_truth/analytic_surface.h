// The ideal surfaces the built-in meshes (harness/case/meshes.h) approximate, in the meshes'
// object coordinates and parametrisation: a sphere centred at the origin, a torus around the z
// axis, a square in z = 0. A mesh's vertices lie on its surface with the surface's exact normal
// there, so a mesh at any tessellation and its surface describe the same object, and the
// difference between a render of the mesh and the ground truth (ground_truth_render.h) is what
// tessellation and the shading method cost.
#pragma once

#include <optional>

#include <glm/glm.hpp>

namespace glc {

struct AnalyticSurface {
  enum class Kind { sphere, torus, square };
  Kind kind = Kind::sphere;
  double radius = 1;        // sphere
  double major_radius = 1;  // torus: distance of the tube's centre line from the z axis
  double minor_radius = 0.25;
  double size = 2;  // square: [-size/2, size/2]^2 in z = 0, normal +z (grid_mesh)
};

struct SurfaceHit {
  double t = 0;                // along the ray, origin + t direction
  glm::dvec3 position{0.0};    // object coordinates
  glm::dvec3 normal{0, 0, 1};  // the surface's exact unit normal there, pointing outwards
};

// The first intersection of the ray origin + t direction, t in [t_min, t_max], with the surface
// (either side). All in double. The torus's quartic is solved by bracketing its first sign
// change on a fine grid over the bounding sphere's chord and bisecting, so a ray that only grazes
// the tube (a double root between two grid points) can be missed: such a ray is within a small
// fraction of a pixel of the silhouette.
std::optional<SurfaceHit> intersect(const AnalyticSurface& surface, const glm::dvec3& origin,
                                    const glm::dvec3& direction, double t_min, double t_max);

}  // namespace glc
