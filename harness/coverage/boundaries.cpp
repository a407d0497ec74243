#include "harness/coverage/boundaries.h"

#include <cmath>
#include <numbers>
#include <optional>

#include <glm/glm.hpp>

#include "harness/coverage/polygon_groups.h"

namespace glc {
namespace {

// Every input reaches GL rounded to float (harness/case/gl_floats.h, relative error up to 6e-8):
// within this relative distance of a boundary, GL's float arithmetic may fall on either side.
constexpr double kRelative = 1e-6;

const std::vector<CoverageItem> kBoundaries = {
    {"boundary.spot_cutoff_0", "boundary", "spot cutoff 0 (only the axis is lit)", "2.14.1"},
    {"boundary.spot_cutoff_90", "boundary", "spot cutoff 90 (a half-space)", "2.14.1"},
    {"boundary.spot_cutoff_180_with_exponent", "boundary",
     "spot cutoff 180 with an exponent (exponent ignored)", "2.14.1"},
    {"boundary.spot_exponent_0", "boundary", "spot exponent 0 on a spot light (a hard edge)",
     "2.14.1"},
    {"boundary.spot_exponent_128", "boundary", "spot exponent 128 on a spot light", "2.14.1"},
    {"boundary.vertex_on_spot_axis", "boundary", "a vertex on the spot axis", "2.14.1"},
    {"boundary.vertex_on_spot_cone", "boundary",
     "a vertex on the cone (P_pli V . s_dli = cos c_rli)", "2.14.1"},
    {"boundary.shininess_0", "boundary", "shininess 0 with a specular term", "2.14.1"},
    {"boundary.shininess_128", "boundary", "shininess 128 with a specular term", "2.14.1"},
    {"boundary.terminator_in_primitive", "boundary",
     "terminator inside a primitive (n . VP_pli changes sign)", "2.14.1"},
    {"boundary.n_dot_VP_zero_at_vertex", "boundary", "n . VP_pli = 0 at a vertex", "2.14.1"},
    {"boundary.default_light_position", "boundary",
     "an enabled light at the default position (0, 0, 1, 0)", "2.14.1 table 6.10"},
    {"boundary.light_at_vertex", "boundary", "a positional light at a vertex (VP_pli = 0)",
     "2.14.1"},
    {"boundary.directional_light", "boundary", "a directional light (position w = 0)", "2.14.1"},
    {"boundary.positional_w_not_1", "boundary", "a positional light with w other than 0 and 1",
     "2.11, 2.14.1"},
    {"boundary.attenuation_constant_0", "boundary", "constant attenuation 0 on a positional light",
     "2.14.1"},
    {"boundary.attenuation_linear_only", "boundary", "attenuation k0 = k2 = 0, k1 > 0", "2.14.1"},
    {"boundary.attenuation_quadratic_only", "boundary", "attenuation k0 = k1 = 0, k2 > 0",
     "2.14.1"},
    {"boundary.attenuation_directional", "boundary",
     "attenuation on a directional light (ignored: att_i = 1)", "2.14.1"},
    {"boundary.negative_color", "boundary", "a negative colour component (any colour in use)",
     "2.14.1, 2.14.6"},
    {"boundary.color_above_one", "boundary", "a colour component above 1", "2.14.1, 2.14.6"},
    {"boundary.back_face_two_side", "boundary", "a back-facing polygon lit two-sided", "2.14.1"},
    {"boundary.zero_normal", "boundary", "a zero normal on a lit vertex", "2.11.3"},
};

bool near(double a, double b, double scale) {
  return std::abs(a - b) <= kRelative * scale;
}

bool rgb_nonzero(const Rgba& c) {
  return c.r != 0 || c.g != 0 || c.b != 0;
}

bool spot(const Light& l) {
  return l.spot_cutoff != 180;
}

// A draw's geometry in eye coordinates (spec 2.11, 2.11.3).
struct EyeVertex {
  bool finite = false;  // w != 0 after the modelview
  glm::dvec3 position{};
  glm::dvec3 normal{};
};

std::vector<EyeVertex> eye_vertices(const Draw& draw) {
  const glm::dmat3 upper(draw.modelview);
  const bool singular = glm::determinant(upper) == 0;
  const glm::dmat3 normal_matrix = singular ? glm::dmat3(0.0) : glm::transpose(glm::inverse(upper));
  std::vector<EyeVertex> out;
  for (const Vertex& v : draw.vertices) {
    const glm::dvec4 p = draw.modelview * v.position;
    EyeVertex e;
    e.finite = p.w != 0;
    if (e.finite) e.position = glm::dvec3(p) / p.w;
    e.normal = normal_matrix * v.normal;
    out.push_back(e);
  }
  return out;
}

// The sign of n . VP_pli (spec 2.14.1) at a vertex: -1, 0 (within kRelative of zero) or 1;
// nothing for a zero normal or an undefined direction.
std::optional<int> n_dot_VP_sign(const EyeVertex& v, const Light& l) {
  const glm::dvec4 p = l.eye_position();
  if (!v.finite && p.w != 0) return std::nullopt;
  const glm::dvec3 VP = p.w != 0 ? glm::dvec3(p) / p.w - v.position : glm::dvec3(p);
  const double scale = glm::length(v.normal) * glm::length(VP);
  if (scale == 0) return std::nullopt;
  const double d = glm::dot(v.normal, VP);
  if (std::abs(d) <= kRelative * scale) return 0;
  return d > 0 ? 1 : -1;
}

// Every colour that reaches the lighting equation or, unlit, the primary colour.
std::vector<Rgba> colors_in_use(const Draw& draw) {
  const FixedFunctionState& s = draw.state;
  std::vector<Rgba> colors;
  if (!s.enable.lighting || s.enable.color_material)
    for (const Vertex& v : draw.vertices) colors.push_back(v.color);
  if (!s.enable.lighting) return colors;
  colors.push_back(s.light_model.ambient);
  for (const Light& l : s.lights)
    if (l.enabled) colors.insert(colors.end(), {l.ambient, l.diffuse, l.specular});
  const auto material = [&](const Material& m) {
    colors.insert(colors.end(), {m.ambient, m.diffuse, m.specular, m.emission});
  };
  material(s.front_material);
  if (s.light_model.two_side) material(s.back_material);
  return colors;
}

void light_boundaries(const Draw& draw, const std::vector<EyeVertex>& eye,
                      std::set<std::string>& hit) {
  const FixedFunctionState& s = draw.state;
  const auto groups = polygon_groups(draw.primitive, eye.size());
  bool any_light_specular = false;
  for (const Light& l : s.lights) {
    if (!l.enabled) continue;
    any_light_specular |= rgb_nonzero(l.specular);
    const bool positional = l.positional();
    if (l.spot_cutoff == 0) hit.insert("boundary.spot_cutoff_0");
    if (l.spot_cutoff == 90) hit.insert("boundary.spot_cutoff_90");
    if (!spot(l) && l.spot_exponent != 0) hit.insert("boundary.spot_cutoff_180_with_exponent");
    if (spot(l) && l.spot_exponent == 0) hit.insert("boundary.spot_exponent_0");
    if (spot(l) && l.spot_exponent == 128) hit.insert("boundary.spot_exponent_128");
    if (l.position == glm::dvec4(0, 0, 1, 0)) hit.insert("boundary.default_light_position");
    if (!positional) hit.insert("boundary.directional_light");
    if (positional && l.position.w != 1) hit.insert("boundary.positional_w_not_1");
    const double k0 = l.constant_attenuation, k1 = l.linear_attenuation,
                 k2 = l.quadratic_attenuation;
    const bool attenuated = k0 != 1 || k1 != 0 || k2 != 0;
    if (!positional && attenuated) hit.insert("boundary.attenuation_directional");
    if (positional && k0 == 0 && (k1 > 0 || k2 > 0)) hit.insert("boundary.attenuation_constant_0");
    if (positional && k0 == 0 && k1 > 0 && k2 == 0) hit.insert("boundary.attenuation_linear_only");
    if (positional && k0 == 0 && k1 == 0 && k2 > 0)
      hit.insert("boundary.attenuation_quadratic_only");

    const glm::dvec4 p = l.eye_position();
    const glm::dvec3 P = positional ? glm::dvec3(p) / p.w : glm::dvec3(0);
    const glm::dvec3 s_dli = l.eye_spot_direction();
    // Spec 2.14.1: spot_i from P_pli V . s_dli against cos(c_rli), both unit vectors.
    const double cos_c = std::cos(l.spot_cutoff * std::numbers::pi / 180);
    for (const EyeVertex& v : eye) {
      if (!positional || !v.finite) continue;
      const glm::dvec3 PV = v.position - P;
      if (glm::length(PV) <= kRelative * std::max(1.0, glm::length(P))) {
        hit.insert("boundary.light_at_vertex");
        continue;
      }
      if (!spot(l) || glm::length(s_dli) == 0) continue;
      const double cos_angle = glm::dot(glm::normalize(PV), glm::normalize(s_dli));
      if (near(cos_angle, 1, 1)) hit.insert("boundary.vertex_on_spot_axis");
      if (near(cos_angle, cos_c, 1)) hit.insert("boundary.vertex_on_spot_cone");
    }
    for (const EyeVertex& v : eye)
      if (n_dot_VP_sign(v, l) == 0) hit.insert("boundary.n_dot_VP_zero_at_vertex");
    for (const auto& g : groups) {
      bool above = false, below = false;
      for (const std::size_t i : g) {
        const std::optional<int> sign = n_dot_VP_sign(eye[i], l);
        above |= sign == 1;
        below |= sign == -1;
      }
      if (above && below) hit.insert("boundary.terminator_in_primitive");
    }
  }
  const auto shininess = [&](const Material& m, bool tracked_specular) {
    if (!any_light_specular || !(rgb_nonzero(m.specular) || tracked_specular)) return;
    if (m.shininess == 0) hit.insert("boundary.shininess_0");
    if (m.shininess == 128) hit.insert("boundary.shininess_128");
  };
  const bool tracks_specular =
      s.enable.color_material && s.color_material.mode == ColorMaterialMode::specular;
  shininess(s.front_material, tracks_specular && s.color_material.face != Face::back);
  if (s.light_model.two_side)
    shininess(s.back_material, tracks_specular && s.color_material.face != Face::front);
}

// Whether a polygon faces back in window coordinates (spec 2.14.1 eq. 2.6: the sign of the
// signed area, against glFrontFace); nothing when a vertex is not in front of the eye.
std::optional<bool> back_facing(const Draw& draw, const std::vector<std::size_t>& group) {
  std::vector<glm::dvec2> ndc;
  for (const std::size_t i : group) {
    const glm::dvec4 clip = draw.projection * draw.modelview * draw.vertices[i].position;
    if (clip.w <= 0) return std::nullopt;
    ndc.push_back(glm::dvec2(clip) / clip.w);
  }
  double area = 0;
  for (std::size_t i = 0; i < ndc.size(); ++i) {
    const glm::dvec2 a = ndc[i], b = ndc[(i + 1) % ndc.size()];
    area += a.x * b.y - b.x * a.y;
  }
  if (area == 0) return std::nullopt;
  return draw.state.front_face == FrontFace::ccw ? area < 0 : area > 0;
}

}  // namespace

const std::vector<CoverageItem>& boundary_items() {
  return kBoundaries;
}

std::set<std::string> boundaries_reached(const Draw& draw) {
  std::set<std::string> hit;
  for (const Rgba& c : colors_in_use(draw))
    for (int k = 0; k < 4; ++k) {
      if (c[k] < 0) hit.insert("boundary.negative_color");
      if (c[k] > 1) hit.insert("boundary.color_above_one");
    }
  if (!draw.state.enable.lighting) return hit;
  const std::vector<EyeVertex> eye = eye_vertices(draw);
  for (const Vertex& v : draw.vertices)
    if (v.normal == glm::dvec3(0)) hit.insert("boundary.zero_normal");
  light_boundaries(draw, eye, hit);
  const bool back_culled = draw.state.enable.cull_face && draw.state.cull_face != Face::front;
  if (draw.state.light_model.two_side && !back_culled)
    for (const auto& g : polygon_groups(draw.primitive, draw.vertices.size()))
      if (back_facing(draw, g) == true) {
        hit.insert("boundary.back_face_two_side");
        break;
      }
  return hit;
}

}  // namespace glc
