#include "harness/stability/stability_case.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "harness/backends/catalog.h"
#include "harness/isolation/isolated_render.h"
#include "harness/isolation/render_case.h"
#include "reference_impl/fragment.h"
#include "reference_impl/render.h"

namespace glc {
namespace {

RenderOptions options_of(const std::string& backend) {
  RenderOptions o;
  o.precision = backend.find("float") != std::string::npos ? Precision::single_precision
                                                           : Precision::double_precision;
  o.shading = backend.starts_with("reference-phong") ? Shading::phong : Shading::fixed_function;
  return o;
}

bool colors_finite(const std::vector<glm::dvec4>& colors) {
  return std::all_of(colors.begin(), colors.end(), [](const glm::dvec4& c) {
    for (int k = 0; k < 4; ++k)
      if (!std::isfinite(c[k]) || c[k] < 0 || c[k] > 1) return false;
    return true;
  });
}

struct VertexRef {
  int draw = 0, vertex = 0;
  double x = 0, y = 0, distance = 0;
};

// The vertices nearest window point (x + 1/2, y + 1/2), nearest first (spec 2.11: window =
// viewport(clip / w_c)), at most `count`.
std::vector<VertexRef> nearest_vertices(const Scene& scene, int x, int y, std::size_t count) {
  std::vector<VertexRef> out;
  for (std::size_t d = 0; d < scene.draws.size(); ++d) {
    const Draw& draw = scene.draws[d];
    const glm::dmat4 clip_from_object = draw.projection * draw.modelview;
    for (std::size_t v = 0; v < draw.vertices.size(); ++v) {
      const glm::dvec4 c = clip_from_object * draw.vertices[v].position;
      if (!(c.w > 0)) continue;
      const double wx = (c.x / c.w + 1) * scene.width / 2, wy = (c.y / c.w + 1) * scene.height / 2;
      const double dist = std::hypot(wx - (x + 0.5), wy - (y + 0.5));
      if (!std::isfinite(dist)) continue;
      out.push_back({static_cast<int>(d), static_cast<int>(v), wx, wy, dist});
    }
  }
  std::sort(out.begin(), out.end(),
            [](const VertexRef& a, const VertexRef& b) { return a.distance < b.distance; });
  if (out.size() > count) out.resize(count);
  return out;
}

std::string fixed1(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

bool is_clear(const Image& im, std::size_t i, const std::array<std::uint8_t, 4>& clear) {
  for (int k = 0; k < 4; ++k)
    if (im.rgba8[4 * i + k] != clear[k]) return false;
  return true;
}

PrecisionDiff precision_diff(const Scene& scene, const std::string& single_backend,
                             const std::string& double_backend, bool& output_finite) {
  PrecisionDiff p;
  p.single_backend = single_backend;
  p.double_backend = double_backend;
  const Image d = render(scene, options_of(double_backend));
  const Image f = render(scene, options_of(single_backend));
  output_finite = output_finite &&
                  colors_finite(render_colors(scene, options_of(double_backend))) &&
                  colors_finite(render_colors(scene, options_of(single_backend)));
  p.stats = compare(d, f, {0, 0}).stats;
  p.over_1lsb = compare(d, f, {1, 0}).stats.over_threshold;
  std::array<std::uint8_t, 4> clear{};
  for (int k = 0; k < 4; ++k) clear[k] = to_unorm8(std::clamp(scene.clear_color[k], 0.0, 1.0));
  for (int y = 0; y < d.height; ++y) {
    for (int x = 0; x < d.width; ++x) {
      const std::size_t i = d.index(x, y);
      int diff = 0;
      for (int k = 0; k < 4; ++k)
        diff = std::max(diff, std::abs(d.rgba8[4 * i + k] - f.rgba8[4 * i + k]));
      const bool d_undefined = d.has_undefined_mask() && d.undefined_mask[i];
      const bool f_undefined = f.has_undefined_mask() && f.undefined_mask[i];
      if (f_undefined && !d_undefined) {
        ++p.float_only_undefined;
        p.float_only_undefined_max = std::max(p.float_only_undefined_max, diff);
      }
      if (d_undefined) continue;
      const bool d_clear = is_clear(d, i, clear), f_clear = is_clear(f, i, clear);
      if (d_clear != f_clear) ++p.coverage_only;
      if (d_clear || f_clear || diff <= p.shading_worst.difference) continue;
      p.shading_worst.x = x;
      p.shading_worst.y = y;
      p.shading_worst.difference = diff;
      for (int k = 0; k < 4; ++k) {
        p.shading_worst.expected[k] = d.rgba8[4 * i + k];
        p.shading_worst.actual[k] = f.rgba8[4 * i + k];
      }
    }
  }
  if (p.shading_worst.difference == 0 || options_of(double_backend).shading == Shading::phong)
    return p;
  // The term carrying the worst shaded pixel's difference, at whichever of its three nearest
  // vertices shows it most (the pixel's colour is interpolated from its triangle's vertices).
  for (const VertexRef& v : nearest_vertices(scene, p.shading_worst.x, p.shading_worst.y, 3)) {
    const Draw& draw = scene.draws[v.draw];
    std::vector<TermBlame> blame = blame_terms(
        make_draw_setup<double>(draw), make_draw_setup<float>(draw), draw.vertices[v.vertex]);
    if (p.blame.empty() || (!blame.empty() && blame.front().lsb > p.blame.front().lsb)) {
      p.blame = std::move(blame);
      p.vertex = "draw " + std::to_string(v.draw) + " vertex " + std::to_string(v.vertex) +
                 ", window (" + fixed1(v.x) + ", " + fixed1(v.y) + ")";
    }
  }
  return p;
}

void scan_nonfinite(const Scene& scene, std::vector<NonFinite>& out) {
  std::map<std::pair<std::string, std::string>, NonFinite> found;
  for (std::size_t d = 0; d < scene.draws.size(); ++d) {
    const Draw& draw = scene.draws[d];
    const DrawSetup<double> sd = make_draw_setup<double>(draw);
    const DrawSetup<float> sf = make_draw_setup<float>(draw);
    for (std::size_t v = 0; v < draw.vertices.size(); ++v) {
      const std::pair<const char*, VertexFactors> both[] = {
          {"double", vertex_factors(sd, draw.vertices[v])},
          {"float", vertex_factors(sf, draw.vertices[v])}};
      for (const auto& [precision, factors] : both) {
        for (const std::string& term : factors.nonfinite) {
          NonFinite& n = found[{term, precision}];
          if (n.vertices++ == 0) {
            n.term = term;
            n.precision = precision;
            n.first = "draw " + std::to_string(d) + " vertex " + std::to_string(v);
          }
        }
      }
    }
  }
  for (auto& [key, n] : found) out.push_back(std::move(n));
}

}  // namespace

std::vector<std::string> mesa_backend_names() {
  std::vector<std::string> out;
  for (const std::string& b : known_backend_names())
    if (needs_isolation(b)) out.push_back(b);
  return out;
}

StabilityCase stability_case(const LoadedCase& loaded, const std::vector<std::string>& backends) {
  StabilityCase s;
  s.name = loaded.name;
  s.description = loaded.description;
  const Scene& scene = loaded.scene;
  s.width = scene.width;
  s.height = scene.height;
  s.fixed_function = precision_diff(scene, "reference-float", "reference", s.output_finite);
  s.phong = precision_diff(scene, "reference-phong-float", "reference-phong", s.output_finite);
  scan_nonfinite(scene, s.nonfinite);
  const Image d = render(scene, options_of("reference"));
  for (std::uint8_t u : d.undefined_mask) s.undefined_pixels += u;
  std::map<std::string, Image> references;
  for (const std::string& backend : backends) {
    BackendDiff b;
    b.backend = backend;
    const ModellingReference m = modelling_reference(backend);
    const RenderVariant model = modelling_variant(m.backend, backend);
    b.versus = model.label();
    if (std::optional<std::string> why =
            cannot_render(backend, loaded.expect.reference_only, loaded.expect.require)) {
      b.failure = RenderFailure{RenderFailure::Kind::not_supported, *why};
      s.backends.push_back(std::move(b));
      continue;
    }
    RenderResult actual = render_variant(loaded, RenderVariant{backend, false});
    if (actual.failure) {
      b.failure = actual.failure;
      s.backends.push_back(std::move(b));
      continue;
    }
    auto it = references.find(b.versus);
    if (it == references.end()) {
      RenderOptions o = options_of(m.backend);
      o.coverage = model.coverage_profile();
      it = references.emplace(b.versus, render(scene, o)).first;
    }
    b.stats = compare(it->second, *actual.image, {1, 0}).stats;
    s.backends.push_back(std::move(b));
  }
  return s;
}

}  // namespace glc
