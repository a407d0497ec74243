// The ground truth of a lit smooth surface: for every pixel centre, the ray through it is
// intersected in double with the ideal surface (analytic_surface.h), and the lighting equation
// (spec 2.14.1) is evaluated there with the exact normal and eye position: no tessellation, no
// interpolation. What flat, Gouraud and Phong shading of a tessellated mesh approximate, and
// what `glconform bench --sweep` measures them against.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "ground_truth/analytic_surface.h"
#include "scene/image.h"
#include "scene/scene.h"

namespace glc {

struct GroundTruth {
  Image image;                        // rgba8, rounded as the reference rounds (spec 2.14.9)
  std::vector<glm::dvec4> colors;     // the colour sum before rounding, clamped to [0, 1] (3.9)
  std::vector<std::uint8_t> covered;  // 1: the ideal silhouette covers the pixel centre
};

// `scene` supplies the framebuffer, clear colour and depth range; `draw` the matrices, the
// fixed-function state and the current colour the surface is lit with (its vertices are not
// used: a mesh draw of the case, whose shade_model is ignored because the truth is smooth).
// Depth test is taken as on (the nearest intersection is seen), culling as off.
GroundTruth render_ground_truth(const Scene& scene, const Draw& draw,
                                const AnalyticSurface& surface);

}  // namespace glc
