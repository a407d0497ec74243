// The reference pipeline in spec order (docs/architecture.md): vertex stage and lighting
// (lighting.h), primitive assembly, clipping, perspective division and viewport, facing and
// culling, rasterization, per-fragment shading, depth test, write. Single-threaded, so the same
// Scene always gives the same bits. This file is the straightforward path, one pixel at a time;
// RenderPath::fast hands each rasterized triangle to fast_fragments.h instead, which gives the
// same bits (docs/fast-reference.md).
#include "reference_impl/render.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "reference_impl/clipping.h"
#include "reference_impl/edge_mask.h"
#include "reference_impl/facing.h"
#include "reference_impl/fast_fragments.h"
#include "reference_impl/fragment.h"
#include "reference_impl/lighting.h"
#include "reference_impl/primitive_assembly.h"
#include "reference_impl/rasterizer.h"
#include "reference_impl/render_target.h"
#include "reference_impl/viewport.h"

namespace glc {

namespace {

// Where each attribute sits in ClipVertex::varyings. Per-vertex shading carries the four lit
// colours (spec 2.14.1: front and back, primary and secondary); Phong carries what the lighting
// equation needs at the fragment: eye position, normal and current colour (for colour
// material).
enum Slot : int {
  front_primary = 0,
  front_secondary = 4,
  back_primary = 8,
  back_secondary = 12,
  eye_position = 0,
  eye_normal = 4,
  current_color = 8,
};

template <typename Real>
RVec4<Real> read4(const std::array<Real, kMaxVaryings>& v, int slot) {
  return {v[slot], v[slot + 1], v[slot + 2], v[slot + 3]};
}

template <typename Real>
void write4(std::array<Real, kMaxVaryings>& v, int slot, const RVec4<Real>& value) {
  for (int i = 0; i < 4; ++i) v[slot + i] = value[i];
}

// One polygon after clipping and the viewport, with what every fragment of it shares.
template <typename Real>
struct WindowPolygon {
  std::vector<WindowVertex<Real>> vertices;
  bool front = true;
  bool back_colors = false;         // two-sided lighting and back-facing: use the back colours
  RVec4<Real> flat_color{Real(0)};  // colour sum of the provoking vertex (spec 2.14.7)
  bool flat_undefined = false;
  RVec4<Real> current_color{Real(0)};  // flat_current_color_: the provoking vertex's
};

template <typename Real>
class DrawRenderer {
 public:
  DrawRenderer(const Draw& draw, const Scene& scene, const RenderOptions& options,
               RenderTarget<Real>& fb)
      : draw_(draw),
        options_(options),
        fb_(fb),
        setup_(make_draw_setup<Real>(draw, options.mistakes, options.deviations)),
        viewport_{scene.width, scene.height, scene.depth_range_near, scene.depth_range_far},
        phong_(options.shading == Shading::phong && draw.state.enable.lighting),
        flat_(!phong_ && draw.state.shade_model == ShadeModel::flat),
        flat_current_color_(phong_ && draw.state.shade_model == ShadeModel::flat) {
    if (options.path == RenderPath::fast && !options.deviations.any())
      fast_.emplace(
          FastDraw<Real>{flat_, phong_, draw.state.enable.depth_test,
                         options.coverage.depth_rounding, &setup_,
                         options.mistakes.unnormalized_interpolated_normal, flat_current_color_},
          fb_);
  }

  void run() {
    transform_and_light();
    // Flat quads are split along v1-v3 so both halves hold the provoking vertex v3; the split
    // follows the shade model whether the draw is lit per vertex or per fragment (the
    // rasterizer's flat state, not the shading, chooses it).
    const QuadDiagonal diagonal = draw_.state.shade_model == ShadeModel::flat
                                      ? QuadDiagonal::v1_v3
                                      : options_.coverage.smooth_quad_diagonal;
    for (const AssembledTriangle& t : assemble(draw_.primitive, int(eye_.size()), diagonal))
      draw(t);
    edges_.mark(options_.coverage, fb_.width, fb_.height, fb_.edge, fast_.has_value());
    for (std::vector<std::uint8_t>* open : open_masks())
      edges_.mark_coverage_ties(options_.coverage, fb_.width, fb_.height, *open,
                                options_.deviations.unsnapped_shared_edge_crack);
  }

  // Where this draw's coverage is open: the undefined mask, and the pixels whose depth it may
  // have written when the depth test is on (RenderTarget::depth_open).
  std::vector<std::vector<std::uint8_t>*> open_masks() {
    if (!draw_.state.enable.depth_test) return {&fb_.undefined};
    return {&fb_.undefined, &fb_.depth_open};
  }

 private:
  // Vertex stage and per-vertex lighting (spec 2.11.3, 2.14.1); Phong lights per fragment.
  void transform_and_light() {
    for (const Vertex& v : draw_.vertices) {
      const EyeVertex<Real> e = transform_vertex(setup_, v);
      eye_.push_back(e);
      lit_.push_back(phong_ ? LitColors<Real>{}
                            : light(setup_, e.eye_position, e.eye_normal, e.color));
    }
  }

  ClipVertex<Real> clip_vertex(int i) const {
    ClipVertex<Real> c;
    c.position = eye_[i].clip_position;
    c.undefined = eye_[i].undefined;
    if (phong_) {
      write4(c.varyings, eye_position, eye_[i].eye_position);
      write4(c.varyings, eye_normal, RVec4<Real>(eye_[i].eye_normal, Real(0)));
      write4(c.varyings, current_color, carried_color(i));
      return c;
    }
    const LitColors<Real>& l = lit_[i];
    write4(c.varyings, front_primary, clamped(l.front_primary));
    write4(c.varyings, front_secondary, clamped(l.front_secondary));
    write4(c.varyings, back_primary, clamped(l.back_primary));
    write4(c.varyings, back_secondary, clamped(l.back_secondary));
    c.undefined = c.undefined || l.undefined;
    return c;
  }

  bool two_side() const { return draw_.state.enable.lighting && draw_.state.light_model.two_side; }

  void draw(const AssembledTriangle& t) {
    std::vector<ClipVertex<Real>> polygon;
    for (int i : t.vertices) polygon.push_back(clip_vertex(i));
    if (flat_current_color_)  // so the edge mask sees the colour each polygon is lit with
      for (ClipVertex<Real>& c : polygon) write4(c.varyings, current_color, provoking_color(t));
    polygon = clip_polygon(polygon);
    if (polygon.empty()) return;
    WindowPolygon<Real> w;
    for (const ClipVertex<Real>& c : polygon) w.vertices.push_back(to_window(c, viewport_));
    const double area = static_cast<double>(signed_area(w.vertices));
    w.front = is_front_facing(area, draw_.state.front_face);
    // Spec 2.14.1 takes the facing from the sign of the area. Within rounding of zero a GL
    // computing in float may take either sign, which shows where culling or two-sided lighting
    // depends on it: the pixels the polygon covers are undefined, drawn or culled.
    const bool facing_open = area_within_rounding(w.vertices) &&
                             (is_culled(true, draw_.state.enable, draw_.state.cull_face) !=
                                  is_culled(false, draw_.state.enable, draw_.state.cull_face) ||
                              two_side());
    if (is_culled(w.front, draw_.state.enable, draw_.state.cull_face)) {
      if (facing_open) mark_covered_undefined(w);
      return;
    }
    // Spec 2.14.1: with two-sided lighting a back-facing polygon takes the back colours.
    w.back_colors = two_side() && !w.front;
    if (flat_) {
      const ClipVertex<Real> p = clip_vertex(t.provoking);
      w.flat_color = shade_per_vertex(p.varyings, w.back_colors);
      w.flat_undefined = p.undefined;
    }
    w.current_color = provoking_color(t);
    // The clipped polygon is drawn as a fan around its first vertex, as Mesa's clipper emits it.
    for (std::size_t i = 1; i + 1 < w.vertices.size(); ++i)
      rasterize({&w.vertices[0], &w.vertices[i], &w.vertices[i + 1]}, w);
    if (facing_open) mark_covered_undefined(w);
  }

  // Sets undefined for every pixel the polygon covers, as the fan draw() rasterizes, and without
  // snapping for the centres on its edges too (an edge-on polygon covers nothing in the
  // reference; a float rasterizer may give it a sliver through the centres on its line: seed
  // 2027 scene 24374, a sphere's pole triangle on softpipe).
  void mark_covered_undefined(const WindowPolygon<Real>& w) {
    for (std::vector<std::uint8_t>* open : open_masks()) {
      for (std::size_t i = 0; i < w.vertices.size(); ++i) {
        const WindowVertex<Real>& a = w.vertices[i];
        const WindowVertex<Real>& b = w.vertices[(i + 1) % w.vertices.size()];
        DrawEdges<Real>::mark_segment_ties(options_.coverage, static_cast<double>(a.x),
                                           static_cast<double>(a.y), static_cast<double>(b.x),
                                           static_cast<double>(b.y), fb_.width, fb_.height, *open);
      }
      for (std::size_t i = 1; i + 1 < w.vertices.size(); ++i)
        rasterize_triangle(
            TriangleCoverage(snapped({&w.vertices[0], &w.vertices[i], &w.vertices[i + 1]}),
                             options_.coverage),
            fb_.width, fb_.height, [&](int x, int y) { (*open)[fb_.index(x, y)] = 1; });
    }
  }

  // The current colour of vertex i as a per-fragment shader carries it in gl_FrontColor: clamped
  // to [0, 1] like every colour a vertex shader writes (spec 2.14.6, which 2.15.3 applies to the
  // colour varyings), so colour material reads at most 1 per component at the fragment.
  RVec4<Real> carried_color(int i) const { return clamped(eye_[i].color); }

  // That colour at the provoking vertex, for flat shading (flat_current_color_).
  RVec4<Real> provoking_color(const AssembledTriangle& t) const {
    return carried_color(t.provoking);
  }

  static RVec4<Real> shade_per_vertex(const std::array<Real, kMaxVaryings>& v, bool back) {
    return color_sum(read4(v, back ? back_primary : front_primary),
                     read4(v, back ? back_secondary : front_secondary));
  }

  // A triangle's vertices on the profile's coverage grid.
  std::array<GridPoint, 3> snapped(const std::array<const WindowVertex<Real>*, 3>& tri) const {
    std::array<GridPoint, 3> grid;
    for (int i = 0; i < 3; ++i) grid[i] = snap_point(tri[i]->x, tri[i]->y, options_.coverage);
    return grid;
  }

  void rasterize(const std::array<const WindowVertex<Real>*, 3>& tri,
                 const WindowPolygon<Real>& w) {
    const CoverageProfile& profile = options_.coverage;
    const std::array<GridPoint, 3> grid = snapped(tri);
    const TriangleCoverage coverage(grid, profile);
    const SnapUncertainty uncertain(tri, grid, profile, fb_.width, fb_.height);
    if (coverage.empty()) {
      for (std::vector<std::uint8_t>* open : open_masks())
        uncertain.mark(coverage, fb_.width, fb_.height, *open);
      return;
    }
    const std::array<const std::array<Real, kMaxVaryings>*, 3> varyings = {
        &tri[0]->varyings, &tri[1]->varyings, &tri[2]->varyings};
    edges_.add_triangle(grid, varyings, w.front, w.flat_color);
    if (fast_)
      fast_->draw({tri, w.back_colors, w.flat_color, w.flat_undefined, w.current_color}, coverage);
    else
      rasterize_triangle(coverage, fb_.width, fb_.height,
                         [&](int x, int y) { fragment(tri, w, x, y); });
    for (std::vector<std::uint8_t>* open : open_masks())
      uncertain.mark(coverage, fb_.width, fb_.height, *open);
  }

  // The vertex coordinates a snapping profile may round either way (other_snap), and the pixels
  // whose coverage the other rounding changes: those are undefined, after the triangle's own
  // fragments are written. The slack is 2^-20 of the framebuffer's larger side, in pixels: a few
  // float ulps of a window position (measured: a vertex 8.7e-7 px from a half step of llvmpipe's
  // 1/256 grid, snapped by llvmpipe the other way than the reference, moved an edge across a
  // pixel centre; seed 2027, scene 18867).
  struct SnapUncertainty {
    std::vector<std::array<GridPoint, 3>> alternatives;
    CoverageProfile profile;

    SnapUncertainty(const std::array<const WindowVertex<Real>*, 3>& tri,
                    const std::array<GridPoint, 3>& grid, const CoverageProfile& p, int width,
                    int height)
        : profile(p) {
      if (p.subpixel_bits == 0) return;
      const double slack =
          std::ldexp(static_cast<double>(std::max({width, height, 1})), p.subpixel_bits - 20);
      for (int i = 0; i < 3; ++i)
        for (const bool is_y : {false, true})
          if (const std::optional<double> other =
                  other_snap(is_y ? tri[i]->y : tri[i]->x, p, slack);
              other && alternatives.size() < 6) {
            std::array<GridPoint, 3> alt = grid;
            (is_y ? alt[i].y : alt[i].x) = *other;
            alternatives.push_back(alt);
          }
    }

    void mark(const TriangleCoverage& coverage, int width, int height,
              std::vector<std::uint8_t>& undefined) const {
      for (const std::array<GridPoint, 3>& alt : alternatives) {
        const TriangleCoverage other(alt, profile);
        PixelBox box = coverage.bounds(width, height);
        const PixelBox b = other.bounds(width, height);
        if (coverage.empty()) box = b;
        if (!other.empty()) {
          box.x0 = std::min(box.x0, b.x0);
          box.y0 = std::min(box.y0, b.y0);
          box.x1 = std::max(box.x1, b.x1);
          box.y1 = std::max(box.y1, b.y1);
        }
        for (int y = box.y0; y <= box.y1; ++y)
          for (int x = box.x0; x <= box.x1; ++x)
            if ((!coverage.empty() && coverage.covers(x, y)) !=
                (!other.empty() && other.covers(x, y)))
              undefined[static_cast<std::size_t>(y) * width + x] = 1;
      }
    }
  };

  // Per-fragment operations: interpolation (spec 3.5.1), shading, colour sum (3.9), depth test
  // (4.1.6), write.
  void fragment(const std::array<const WindowVertex<Real>*, 3>& tri, const WindowPolygon<Real>& w,
                int x, int y) {
    const std::array<Real, 3> abc = barycentric(tri, Real(x) + Real(0.5), Real(y) + Real(0.5));
    const std::size_t at = fb_.index(x, y);
    bool tie = false;
    if (draw_.state.enable.depth_test) {
      const std::uint32_t z =
          to_depth24(interpolate_depth(tri, abc), options_.coverage.depth_rounding);
      tie = depth_tie(z, fb_.depth[at]) || fb_.depth_open[at] != 0;
      if (!depth_test_less(z, fb_.depth[at])) {
        if (tie) fb_.undefined[at] = 1;  // a GL may have kept this fragment
        return;
      }
      fb_.depth[at] = z;
    }
    bool undefined = false;
    fb_.color[at] = shade(tri, w, abc, undefined);
    fb_.undefined[at] = undefined || tie ? 1 : 0;
  }

  RVec4<Real> shade(const std::array<const WindowVertex<Real>*, 3>& tri,
                    const WindowPolygon<Real>& w, const std::array<Real, 3>& abc,
                    bool& undefined) const {
    if (flat_) {
      undefined = w.flat_undefined;
      return w.flat_color;
    }
    undefined = tri[0]->undefined || tri[1]->undefined || tri[2]->undefined;
    const std::array<Real, 3> k = perspective_weights(tri, abc);
    std::array<Real, kMaxVaryings> v{};
    for (int i = 0; i < kMaxVaryings; ++i)
      v[i] = k[0] * tri[0]->varyings[i] + k[1] * tri[1]->varyings[i] + k[2] * tri[2]->varyings[i];
    if (!phong_) return shade_per_vertex(v, w.back_colors);
    return shade_phong(v, flat_current_color_ ? w.current_color : read4(v, current_color),
                       w.back_colors, undefined);
  }

  // Phong shading: the interpolated normal renormalized, and the same lighting code as per
  // vertex run at the fragment's interpolated eye position, with `color` as the current colour.
  RVec4<Real> shade_phong(const std::array<Real, kMaxVaryings>& v, const RVec4<Real>& color,
                          bool back, bool& undefined) const {
    RVec3<Real> n(v[eye_normal], v[eye_normal + 1], v[eye_normal + 2]);
    const Real length = glm::length(n);
    if (options_.mistakes.unnormalized_interpolated_normal)
      undefined = undefined || !(length > Real(0));  // the deliberate mistake: n as interpolated
    else if (length > Real(0))
      n /= length;
    else
      undefined = true;  // a zero normal has no direction; lit as the zero normal
    const LitColors<Real> l = light(setup_, read4(v, eye_position), n, color);
    undefined = undefined || l.undefined;
    return back ? color_sum(clamped(l.back_primary), clamped(l.back_secondary))
                : color_sum(clamped(l.front_primary), clamped(l.front_secondary));
  }

  const Draw& draw_;
  const RenderOptions& options_;
  RenderTarget<Real>& fb_;
  DrawSetup<Real> setup_;
  Viewport viewport_;
  // Phong lights per fragment whenever lighting is on, whatever the shade model; without
  // lighting there is nothing to light, and the draw is shaded as fixed function.
  bool phong_;
  bool flat_;  // shade_model flat under fixed-function shading (spec 2.14.7)
  // Phong under shade_model flat. Spec 2.14.7 flat-shades the colour varyings a vertex shader
  // writes (gl_FrontColor and the others), and a per-fragment shader carries the current
  // colour, which colour material reads, in gl_FrontColor: so each polygon is lit with its
  // provoking vertex's current colour, while normal and eye position stay interpolated.
  bool flat_current_color_;
  std::vector<EyeVertex<Real>> eye_;
  std::vector<LitColors<Real>> lit_;
  DrawEdges<Real> edges_{flat_};
  std::optional<FastFragments<Real>> fast_;  // RenderPath::fast: the per-fragment stages
};

template <typename Real>
Image to_image(RenderTarget<Real>&& fb) {
  Image image(fb.width, fb.height);
  if (fb.kept == KeptColor::rgba8)
    image.rgba8 = std::move(fb.rgba8);
  else
    for (std::size_t i = 0; i < fb.color.size(); ++i)
      for (int c = 0; c < 4; ++c) image.rgba8[i * 4 + c] = to_unorm8(fb.color[i][c]);
  image.edge_mask = std::move(fb.edge);
  image.undefined_mask = std::move(fb.undefined);
  return image;
}

// The fast path keeps the colours converted when only the image is wanted.
bool same_material(const Material& a, const Material& b) {
  return a.ambient == b.ambient && a.diffuse == b.diffuse && a.specular == b.specular &&
         a.emission == b.emission && a.shininess == b.shininess;
}

// For previous_draw_material: the last draw before draw i whose material differs from draw i's.
// Draws with the same state (the parts of one mesh) reach Mesa as one buffer, so the material
// uniforms lag behind the whole run, not one draw (measured: a triangle then a sphere of six
// strips, every strip lit with the triangle's ambient on the three GLSL programs, seed 2028).
const Draw* last_other_material(const Scene& scene, std::size_t i) {
  const FixedFunctionState& s = scene.draws[i].state;
  for (std::size_t j = i; j-- > 0;) {
    const FixedFunctionState& t = scene.draws[j].state;
    if (!same_material(t.front_material, s.front_material) ||
        !same_material(t.back_material, s.back_material))
      return &scene.draws[j];
  }
  return nullptr;
}

template <typename Real>
RenderTarget<Real> render_in(const Scene& scene, const RenderOptions& options, bool want_colors) {
  const KeptColor kept =
      options.path == RenderPath::fast && !options.deviations.any() && !want_colors
          ? KeptColor::rgba8
          : KeptColor::real;
  RenderTarget<Real> fb(scene, options.coverage, kept);
  // The modelled deviations of a draw whose material Mesa holds as uniforms, and of one that
  // takes it per vertex (modelled_deviations.h, uniform_material_draws).
  RenderOptions uniform = options, per_vertex = options;
  uniform.deviations.per_vertex_back_material = false;
  uniform.deviations.previous_draw_material = false;
  per_vertex.deviations.zero_shininess_lit = false;
  for (std::size_t i = 0; i < scene.draws.size(); ++i) {
    const bool in = (options.deviations.uniform_material_draws >> std::min<std::size_t>(i, 63)) & 1;
    if (const Draw* before = !in && options.deviations.previous_draw_material
                                 ? last_other_material(scene, i)
                                 : nullptr) {
      Draw lagging = scene.draws[i];  // lit with the material of the last draw before its run
      lagging.state.front_material = before->state.front_material;
      lagging.state.back_material = before->state.back_material;
      DrawRenderer<Real>(lagging, scene, per_vertex, fb).run();
      continue;
    }
    DrawRenderer<Real>(scene.draws[i], scene, in ? uniform : per_vertex, fb).run();
  }
  return fb;
}

template <typename Real>
std::vector<glm::dvec4> colors_of(const RenderTarget<Real>& fb) {
  std::vector<glm::dvec4> colors(fb.color.size());
  for (std::size_t i = 0; i < fb.color.size(); ++i) colors[i] = glm::dvec4(fb.color[i]);
  return colors;
}

}  // namespace

Image render(const Scene& scene, const RenderOptions& options) {
  if (scene.width <= 0 || scene.height <= 0) return Image(0, 0);
  return options.precision == Precision::double_precision
             ? to_image(render_in<double>(scene, options, false))
             : to_image(render_in<float>(scene, options, false));
}

std::vector<glm::dvec4> render_colors(const Scene& scene, const RenderOptions& options) {
  if (scene.width <= 0 || scene.height <= 0) return {};
  return options.precision == Precision::double_precision
             ? colors_of(render_in<double>(scene, options, true))
             : colors_of(render_in<float>(scene, options, true));
}

}  // namespace glc
