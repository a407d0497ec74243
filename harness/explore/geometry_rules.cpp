#include "harness/explore/geometry_rules.h"

#include <cmath>
#include <vector>

#include "reference_impl/primitive_assembly.h"

namespace glc {
namespace {

// Convex: every turn the same way (straight ones aside) and the turns adding up to one turn
// (a star polygon turns the same way at every vertex but winds more than once). A polygon of
// zero area draws nothing whichever way it is split, so it passes.
bool convex_or_empty(const std::vector<glm::dvec2>& p) {
  const std::size_t n = p.size();
  double area = 0, extent = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec2 a = p[i], b = p[(i + 1) % n];
    area += a.x * b.y - a.y * b.x;
    extent = std::max(extent, glm::length(b - a));
  }
  if (std::abs(area) <= 1e-9 * extent * extent) return true;
  int sign = 0;
  double winding = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec2 a = p[(i + 1) % n] - p[i];
    const glm::dvec2 b = p[(i + 2) % n] - p[(i + 1) % n];
    const double cross = a.x * b.y - a.y * b.x;
    const double scale = glm::length(a) * glm::length(b);
    if (scale == 0) continue;  // a repeated vertex
    if (std::abs(cross) <= 1e-9 * scale) {
      if (glm::dot(a, b) < 0) return false;  // folds back on itself
      continue;
    }
    const int s = cross > 0 ? 1 : -1;
    if (sign != 0 && s != sign) return false;
    sign = s;
    winding += std::atan2(cross, glm::dot(a, b));
  }
  return std::abs(std::abs(winding) - 2 * 3.141592653589793) < 1e-6;
}

// Within float rounding of a near or far clip plane: |z_c -+ w_c| <= 2^-20 |w_c|, far above
// double's rounding and just above float's (2^-24 per operation, a few operations).
bool on_z_plane(const glm::dvec4& c, double side) {
  return std::abs(c.z - side * c.w) <= std::ldexp(std::abs(c.w), -20);
}

// Whether some triangle of the draw lies in the near or the far clip plane: spec 2.12 keeps a
// point on the boundary of the clip volume, so in exact arithmetic the face is drawn, but a GL
// computes z_c and w_c in its own precision and puts it on either side (measured: a cube of
// size 2 with its back face at the near plane of an ortho projection, z_eye = -1 = -near, is
// drawn by every Mesa path and clipped by the reference, whose double z_c came out below -w_c).
bool face_in_z_plane(const Draw& draw, const std::vector<glm::dvec4>& clip) {
  for (const AssembledTriangle& t :
       assemble(draw.primitive, static_cast<int>(clip.size()), QuadDiagonal::v0_v2))
    for (const double side : {-1.0, 1.0}) {
      bool all = true;
      for (const int i : t.vertices)
        all = all && on_z_plane(clip[static_cast<std::size_t>(i)], side);
      if (all) return true;
    }
  return false;
}

}  // namespace

std::string open_polygon_reason(const Scene& scene) {
  for (std::size_t d = 0; d < scene.draws.size(); ++d) {
    const Draw& draw = scene.draws[d];
    const glm::dmat4 clip_from_object = draw.projection * draw.modelview;
    std::vector<glm::dvec2> window;
    std::vector<bool> outside;  // beyond the clip volume (spec 2.12)
    std::vector<glm::dvec4> clip;
    bool behind = false;
    for (const Vertex& v : draw.vertices) {
      const glm::dvec4 c = clip_from_object * v.position;
      clip.push_back(c);
      behind = behind || c.w <= 0;
      outside.push_back(!(std::abs(c.x) <= c.w && std::abs(c.y) <= c.w && std::abs(c.z) <= c.w));
      // Window x and y up to the viewport's scale, which keeps convexity as long as the
      // aspect is positive.
      window.push_back(c.w > 0 ? glm::dvec2(c.x / c.w * scene.width, c.y / c.w * scene.height)
                               : glm::dvec2(0));
    }
    if (face_in_z_plane(draw, clip))
      return "draw " + std::to_string(d) + ": a face lies in the near or far clip plane";
    std::vector<std::vector<glm::dvec2>> polygons;
    bool clipped = false;  // some polygon has a vertex outside the clip volume
    const std::size_t n = window.size();
    switch (draw.primitive) {
      case Primitive::quads:
        for (std::size_t i = 0; i + 4 <= n; i += 4) {
          polygons.push_back({window[i], window[i + 1], window[i + 2], window[i + 3]});
          clipped = clipped || outside[i] || outside[i + 1] || outside[i + 2] || outside[i + 3];
        }
        break;
      case Primitive::quad_strip:
        for (std::size_t i = 0; i + 4 <= n; i += 2) {
          polygons.push_back({window[i], window[i + 1], window[i + 3], window[i + 2]});
          clipped = clipped || outside[i] || outside[i + 1] || outside[i + 2] || outside[i + 3];
        }
        break;
      case Primitive::polygon:
        if (n > 3) polygons.push_back(window);
        for (std::size_t i = 0; n > 3 && i < n; ++i) clipped = clipped || outside[i];
        break;
      default:
        break;
    }
    if (polygons.empty()) continue;
    const std::string where = "draw " + std::to_string(d);
    if (behind) return where + ": a polygon vertex has clip w <= 0";
    for (const auto& p : polygons)
      if (!convex_or_empty(p)) return where + ": a polygon is not convex in window space";
    // Spec 3.5.1 lets a polygon of more than three vertices take any convex combination of its
    // vertices' values; the reference models each driver's split of a whole quad or polygon, but
    // not how a driver triangulates what clipping (2.12) leaves of one.
    if (clipped && draw.state.shade_model == ShadeModel::smooth)
      return where + ": a smooth-shaded polygon of more than three vertices is clipped";
  }
  return {};
}

}  // namespace glc
