#include "ground_truth/ground_truth_render.h"

#include "reference_impl/fragment.h"
#include "reference_impl/lighting.h"

namespace glc {
namespace {

glm::dvec3 unproject(const glm::dmat4& object_from_ndc, double x, double y, double z) {
  const glm::dvec4 p = object_from_ndc * glm::dvec4(x, y, z, 1);
  return glm::dvec3(p) / p.w;
}

}  // namespace

GroundTruth render_ground_truth(const Scene& scene, const Draw& draw,
                                const AnalyticSurface& surface) {
  GroundTruth out;
  out.image = Image(scene.width, scene.height);
  const std::size_t n = static_cast<std::size_t>(scene.width) * scene.height;
  const glm::dvec4 clear = glm::clamp(scene.clear_color, 0.0, 1.0);
  out.colors.assign(n, clear);
  out.covered.assign(n, 0);
  out.image.undefined_mask.assign(n, 0);
  Draw smooth = draw;
  smooth.state.shade_model = ShadeModel::smooth;
  const DrawSetup<double> setup = make_draw_setup<double>(smooth);
  const Rgba current_color = draw.vertices.empty() ? Rgba{1, 1, 1, 1} : draw.vertices[0].color;
  // Spec 2.11, 2.11.1: window = viewport(ndc), ndc = clip / w_c, clip = P M object. A pixel
  // centre (x + 1/2, y + 1/2) is ndc 2 (x + 1/2) / width - 1; the ray runs from the near plane
  // (ndc z = -1) to the far plane (+1), so t in [0, 1] is the clip volume's depth.
  const glm::dmat4 object_from_ndc = glm::inverse(draw.projection * draw.modelview);
  for (int y = 0; y < scene.height; ++y) {
    for (int x = 0; x < scene.width; ++x) {
      const double nx = 2 * (x + 0.5) / scene.width - 1;
      const double ny = 2 * (y + 0.5) / scene.height - 1;
      const glm::dvec3 near = unproject(object_from_ndc, nx, ny, -1);
      const glm::dvec3 far = unproject(object_from_ndc, nx, ny, 1);
      const std::optional<SurfaceHit> hit = intersect(surface, near, far - near, 0, 1);
      const std::size_t i = out.image.index(x, y);
      if (hit) {
        Vertex v;
        v.position = glm::dvec4(hit->position, 1);
        v.normal = hit->normal;
        v.color = current_color;
        // Spec 2.11.3 (the normal by the inverse transpose, NORMALIZE as enabled), then the
        // lighting equation of 2.14.1 at the exact point; without two-sided lighting the front
        // colours light both faces (2.14.1), with it the facing of the exact normal decides.
        const EyeVertex<double> e = transform_vertex(setup, v);
        const LitColors<double> lit = light(setup, e.eye_position, e.eye_normal, e.color);
        const glm::dvec3 eye_ray = glm::dmat3(draw.modelview) * (far - near);
        const bool back = smooth.state.light_model.two_side && glm::dot(eye_ray, e.eye_normal) > 0;
        const glm::dvec4 c = back ? color_sum(lit.back_primary, lit.back_secondary)
                                  : color_sum(lit.front_primary, lit.front_secondary);
        out.colors[i] = c;
        out.covered[i] = 1;
        out.image.undefined_mask[i] = lit.undefined || e.undefined;
      }
      std::uint8_t* px = out.image.pixel(x, y);
      for (int c = 0; c < 4; ++c) px[c] = to_unorm8(out.colors[i][c]);
    }
  }
  return out;
}

}  // namespace glc
