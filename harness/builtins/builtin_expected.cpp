#include "harness/builtins/builtin_expected.h"

#include <algorithm>
#include <cmath>

namespace glc {
namespace {

using Q = BuiltinQuantity;

constexpr double u = 1.0 / (1 << 24);  // the unit roundoff of float, 2^-24

double sent(double x) {
  return static_cast<double>(static_cast<float>(x));
}
glm::dvec4 sent(const glm::dvec4& v) {
  return {sent(v.x), sent(v.y), sent(v.z), sent(v.w)};
}
glm::dmat4 sent(const glm::dmat4& m) {
  glm::dmat4 out;
  for (int c = 0; c < 4; ++c) out[c] = sent(m[c]);
  return out;
}

template <typename M>
M absolute(const M& m) {
  M out = m;
  for (int c = 0; c < M::length(); ++c) out[c] = glm::abs(m[c]);
  return out;
}

// max over rows of the row's absolute sum: the infinity norm.
template <typename M>
double norm_inf(const M& m) {
  double best = 0;
  for (int r = 0; r < M::length(); ++r) {
    double row = 0;
    for (int c = 0; c < M::length(); ++c) row += std::abs(m[c][r]);
    best = std::max(best, row);
  }
  return best;
}

template <typename M>
double max_abs(const M& m) {
  double best = 0;
  for (int c = 0; c < M::length(); ++c)
    for (int r = 0; r < M::length(); ++r) best = std::max(best, std::abs(m[c][r]));
  return best;
}

ExpectedMember undefined(std::string why) {
  ExpectedMember e;
  e.defined = false;
  e.derivation = std::move(why);
  return e;
}

ExpectedMember stored(const glm::dvec4& value, std::string derivation) {
  ExpectedMember e;
  e.value = value;
  e.derivation = std::move(derivation);
  return e;
}

ExpectedMember scalar(double value, std::string derivation) {
  return stored({value, 0, 0, 0}, std::move(derivation));
}

// Column c of the inverse of m, or undefined for a singular m. A float inversion's error is
// bounded to first order by a small multiple of u times the condition number times the
// inverse's entries (Higham, Accuracy and Stability of Numerical Algorithms, 14.1); 32 covers
// Gaussian elimination and the cofactor expansion for n <= 4.
template <typename M>
ExpectedMember inverse_column(const M& m, int column, double extra_roundings,
                              std::string derivation) {
  if (glm::determinant(m) == 0.0)
    return undefined("the matrix is singular, so its inverse does not exist (" + derivation + ")");
  const M inverse = glm::inverse(m);
  const double condition = norm_inf(m) * norm_inf(inverse);
  if (!std::isfinite(condition) || condition * u > 1e-2)
    return undefined("the matrix is too ill-conditioned (condition number " +
                     std::to_string(condition) + ") for a float inverse to be bounded (" +
                     derivation + ")");
  ExpectedMember e;
  for (int r = 0; r < M::length(); ++r) e.value[r] = inverse[column][r];
  const double bound = (32 + extra_roundings) * u * condition * max_abs(inverse);
  for (int r = 0; r < M::length(); ++r) e.bound[r] = bound;
  e.derivation = std::move(derivation);
  return e;
}

// Spec 2.14.3: with COLOR_MATERIAL enabled, the parameters the mode names, of the face(s) it
// names, track the current colour; at the probe the current colour is the draw's first vertex
// colour (builtin_readback.h).
Material material_at_draw(const Draw& draw, bool back) {
  const FixedFunctionState& s = draw.state;
  Material m = back ? s.back_material : s.front_material;
  const bool tracked =
      s.enable.color_material && (s.color_material.face == Face::front_and_back ||
                                  s.color_material.face == (back ? Face::back : Face::front));
  if (!tracked) return m;
  const Rgba c = draw.vertices.empty() ? Rgba(1, 1, 1, 1) : sent(draw.vertices.front().color);
  switch (s.color_material.mode) {
    case ColorMaterialMode::emission:
      m.emission = c;
      break;
    case ColorMaterialMode::ambient:
      m.ambient = c;
      break;
    case ColorMaterialMode::diffuse:
      m.diffuse = c;
      break;
    case ColorMaterialMode::specular:
      m.specular = c;
      break;
    case ColorMaterialMode::ambient_and_diffuse:
      m.ambient = c;
      m.diffuse = c;
      break;
  }
  return m;
}

// a * b component by component, one rounding each.
ExpectedMember product(const Rgba& a, const Rgba& b, std::string derivation) {
  ExpectedMember e;
  e.value = sent(a) * sent(b);
  e.bound = 2 * u * glm::abs(e.value);
  e.derivation = std::move(derivation);
  return e;
}

ExpectedMember light_member(const BuiltinMember& member, const Draw& draw) {
  const Light& light = draw.state.lights[static_cast<std::size_t>(member.light)];
  const glm::dmat4 E = sent(light.eye_from_specification);
  const glm::dvec4 P = sent(light.position);
  switch (member.quantity) {
    case Q::light_ambient:
      return stored(sent(light.ambient), "a_cli as glLightfv(GL_AMBIENT) gave it (2.14.1)");
    case Q::light_diffuse:
      return stored(sent(light.diffuse), "d_cli as glLightfv(GL_DIFFUSE) gave it (2.14.1)");
    case Q::light_specular:
      return stored(sent(light.specular), "s_cli as glLightfv(GL_SPECULAR) gave it (2.14.1)");
    case Q::light_position: {
      ExpectedMember e;
      e.value = E * P;
      e.bound = 5 * u * (absolute(E) * glm::abs(P));
      e.derivation = "P_pli: the position times the modelview current at glLightfv (2.14.1)";
      return e;
    }
    case Q::light_half_vector: {
      const glm::dvec4 eye = E * P;
      if (eye.w != 0.0)
        return undefined(
            "the light is positional, so h_i = VP_pli + VP_e depends on the vertex (2.14.1) and "
            "the spec derives no uniform value");
      if (draw.state.light_model.local_viewer)
        return undefined(
            "the local viewer makes VP_e depend on the vertex, so h_i does too (2.14.1)");
      const glm::dvec3 VP_pli = glm::normalize(glm::dvec3(eye));
      const glm::dvec3 h_i = VP_pli + glm::dvec3(0, 0, 1);
      const double length = glm::length(h_i);
      if (length == 0.0)
        return undefined("the light shines along +z, so h_i = VP_pli + (0, 0, 1) is zero");
      ExpectedMember e;
      e.value = glm::dvec4(h_i / length, 0.0);
      e.bound = glm::dvec4(16 * u / length);
      e.compared = 3;
      e.direction = true;
      e.derivation =
          "h_i = VP_pli + (0, 0, 1) for a directional light and the infinite viewer, "
          "VP_pli = P_pli.xyz normalized (2.14.1), compared as a direction";
      return e;
    }
    case Q::light_spot_direction: {
      const glm::dmat3 E3(E);
      const glm::dvec3 s = glm::dvec3(sent(glm::dvec4(light.spot_direction, 0)));
      ExpectedMember e;
      e.value = glm::dvec4(E3 * s, 0.0);
      e.bound = glm::dvec4(4 * u * (absolute(E3) * glm::abs(s)), 0.0);
      e.derivation = "s_dli times the upper 3x3 of the modelview at glLightfv (2.14.1)";
      return e;
    }
    case Q::light_spot_exponent:
      return scalar(sent(light.spot_exponent), "s_rli as glLightf(GL_SPOT_EXPONENT) gave it");
    case Q::light_spot_cutoff:
      return scalar(sent(light.spot_cutoff), "c_rli as glLightf(GL_SPOT_CUTOFF) gave it");
    case Q::light_spot_cos_cutoff: {
      const double radians = sent(light.spot_cutoff) * M_PI / 180.0;
      ExpectedMember e = scalar(std::cos(radians), "cos(c_rli) (GLSL 1.20 7.5)");
      e.bound.x = 4 * u * (1 + std::abs(radians * std::sin(radians)));
      return e;
    }
    case Q::light_constant_attenuation:
      return scalar(sent(light.constant_attenuation), "k_0i as glLightf gave it (2.14.1)");
    case Q::light_linear_attenuation:
      return scalar(sent(light.linear_attenuation), "k_1i as glLightf gave it (2.14.1)");
    case Q::light_quadratic_attenuation:
      return scalar(sent(light.quadratic_attenuation), "k_2i as glLightf gave it (2.14.1)");
    default:
      return undefined("not a light member");
  }
}

}  // namespace

ExpectedMember expected_member(const BuiltinMember& member, const Draw& draw) {
  const glm::dmat4 MV = sent(draw.modelview);
  const glm::dmat4 P = sent(draw.projection);
  const int c = member.column;
  switch (member.quantity) {
    case Q::modelview_matrix:
      return stored(MV[c], "the modelview as glLoadMatrixf gave it (2.11.2)");
    case Q::projection_matrix:
      return stored(P[c], "the projection as glLoadMatrixf gave it (2.11.2)");
    case Q::modelview_projection_matrix: {
      ExpectedMember e;
      e.value = (P * MV)[c];
      e.bound = 5 * u * (absolute(P) * absolute(MV))[c];
      e.derivation = "the projection times the modelview (GLSL 1.20 7.5)";
      return e;
    }
    case Q::modelview_matrix_inverse:
      return inverse_column(MV, c, 0, "the inverse of the modelview (GLSL 1.20 7.5)");
    case Q::projection_matrix_inverse:
      return inverse_column(P, c, 0, "the inverse of the projection (GLSL 1.20 7.5)");
    case Q::modelview_projection_matrix_inverse:
      return inverse_column(P * MV, c, 8,
                            "the inverse of the projection times the modelview (GLSL 1.20 7.5)");
    case Q::normal_matrix: {
      // GLSL 1.20 7.5: the transpose of the inverse of the upper leftmost 3x3 of the modelview,
      // the matrix normals are transformed by (2.11.3: n' = n M^-1).
      const glm::dmat3 M3(MV);
      ExpectedMember inverse = inverse_column(glm::transpose(M3), c, 0,
                                              "the transpose of the inverse of the modelview's "
                                              "upper 3x3 (2.11.3, GLSL 1.20 7.5)");
      inverse.bound.w = 0;
      return inverse;
    }
    case Q::normal_scale: {
      // Spec 2.11.3: f = 1 / sqrt(m31^2 + m32^2 + m33^2), the m3j being the third row of the
      // inverse of the upper 3x3, i.e. the third column of the normal matrix.
      const glm::dmat3 M3(MV);
      if (glm::determinant(M3) == 0.0)
        return undefined("the modelview's upper 3x3 is singular, so f is not defined (2.11.3)");
      const glm::dmat3 inverse = glm::inverse(M3);
      const double f = 1.0 / glm::length(glm::dvec3(inverse[0][2], inverse[1][2], inverse[2][2]));
      ExpectedMember e = scalar(f, "f = 1 / |third row of the inverse of the upper 3x3| (2.11.3)");
      e.bound.x = 32 * u * norm_inf(M3) * norm_inf(inverse) * f;
      return e;
    }
    case Q::light_model_ambient:
      return stored(sent(draw.state.light_model.ambient),
                    "a_cs as glLightModelfv(GL_LIGHT_MODEL_AMBIENT) gave it (2.14.1)");
    case Q::material_emission:
      return stored(sent(material_at_draw(draw, member.back).emission),
                    "e_cm: glMaterialfv, or the current colour under COLOR_MATERIAL (2.14.3)");
    case Q::material_ambient:
      return stored(sent(material_at_draw(draw, member.back).ambient),
                    "a_cm: glMaterialfv, or the current colour under COLOR_MATERIAL (2.14.3)");
    case Q::material_diffuse:
      return stored(sent(material_at_draw(draw, member.back).diffuse),
                    "d_cm: glMaterialfv, or the current colour under COLOR_MATERIAL (2.14.3)");
    case Q::material_specular:
      return stored(sent(material_at_draw(draw, member.back).specular),
                    "s_cm: glMaterialfv, or the current colour under COLOR_MATERIAL (2.14.3)");
    case Q::material_shininess:
      return scalar(sent(material_at_draw(draw, member.back).shininess),
                    "s_rm as glMaterialf(GL_SHININESS) gave it (2.14.1)");
    case Q::light_model_product_scene_color: {
      const Material m = material_at_draw(draw, member.back);
      const Rgba a_cs = sent(draw.state.light_model.ambient);
      ExpectedMember e;
      e.value = sent(m.emission) + sent(m.ambient) * a_cs;
      e.bound = 3 * u * (glm::abs(sent(m.emission)) + glm::abs(sent(m.ambient) * a_cs));
      e.compared = 3;
      e.derivation =
          "e_cm + a_cm * a_cs (GLSL 1.20 7.5), red, green and blue; the spec gives no rule for "
          "its alpha";
      return e;
    }
    case Q::light_product_ambient:
    case Q::light_product_diffuse:
    case Q::light_product_specular: {
      const Material m = material_at_draw(draw, member.back);
      const Light& l = draw.state.lights[static_cast<std::size_t>(member.light)];
      if (member.quantity == Q::light_product_ambient)
        return product(m.ambient, l.ambient, "a_cm * a_cli (GLSL 1.20 7.5)");
      if (member.quantity == Q::light_product_diffuse)
        return product(m.diffuse, l.diffuse, "d_cm * d_cli (GLSL 1.20 7.5)");
      return product(m.specular, l.specular, "s_cm * s_cli (GLSL 1.20 7.5)");
    }
    default:
      return light_member(member, draw);
  }
}

}  // namespace glc
