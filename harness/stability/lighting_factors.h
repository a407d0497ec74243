// The lighting equation of spec 2.14.1 taken apart at one vertex, so that float and double can be
// compared term by term:
//   c = e_cm + a_cm a_cs + sum_i att_i spot_i [a_cm a_cli + (n . VP_pli) d_cm d_cli
//                                             + f_i (n . h_i)^s_rm s_cm s_cli]
// The factors (att_i, spot_i, n . VP_pli, f_i (n . h_i)^s_rm) are evaluated in the precision of
// a DrawSetup<Real> with the reference's own vertex stage (transform_vertex), spot_factor and
// attenuation_factor (reference_impl/lighting.h); the sum is formed in double from any mix of
// float and double factors, which is how a difference between the precisions is laid at one term.
// Front face, one-sided, the half-vector specular of GL; colour material, two-sided lighting and
// the reflection model are left to the whole-colour comparison.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "reference_impl/lighting.h"
#include "scene/scene.h"

namespace glc {

struct LightFactors {
  double att = 1;       // att_i
  double spot = 1;      // spot_i
  double n_dot_VP = 0;  // n (.) VP_pli, clamped at 0
  double specular = 0;  // f_i (n (.) h_i)^s_rm
};

struct VertexFactors {
  glm::dvec4 eye_position{0, 0, 0, 1};  // the vertex stage's output (spec 2.11.3)
  glm::dvec3 eye_normal{0, 0, 1};
  std::array<LightFactors, kMaxLights> lights{};
  int light_count = 0;  // the enabled lights, in index order, as LightingSetup holds them
  // The names of the factors that were NaN or infinite ("eye position", "light 0 att", ...).
  std::vector<std::string> nonfinite;
};

template <typename Real>
VertexFactors vertex_factors(const DrawSetup<Real>& setup, const Vertex& vertex);

// The factors of each light at a given eye position and normal, in the setup's precision.
template <typename Real>
VertexFactors light_factors(const DrawSetup<Real>& setup, const glm::dvec4& eye_position,
                            const glm::dvec3& eye_normal);

// c (RGB) from the factors and the double setup's materials and light colours, clamped to [0, 1]
// (spec 2.14.6). Without lighting, the clamped current colour.
glm::dvec3 color_from_factors(const DrawSetup<double>& setup, const VertexFactors& f,
                              const glm::dvec4& current_color);

// Which factor carries the difference between float and double at one vertex.
struct TermBlame {
  std::string term;  // "vertex stage (eye position, normal)", "light 0 specular (n.h)^s"
  double lsb = 0;    // how far the colour moves when only this term is taken from float
  // The factor in each precision; for the vertex stage how far float's eye position
  // (float_value) and eye normal (double_value) are from double's.
  double float_value = 0;
  double double_value = 0;
};

// Every term ranked by its LSB effect, largest first.
std::vector<TermBlame> blame_terms(const DrawSetup<double>& d, const DrawSetup<float>& f,
                                   const Vertex& vertex);

}  // namespace glc
