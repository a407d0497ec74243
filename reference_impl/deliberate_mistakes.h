// Deliberate departures from OpenGL 2.1 that the reference can make on request. These are NOT
// GL: they exist only to model the errors students commonly make in lighting shaders, so that a
// grader can render "the reference with mistake X" and compare it with a student's image
// (harness/grade/mistakes.h, docs/mistakes.md). With every flag false (the default) the
// reference computes exactly what the spec says, bit for bit as without this struct.
#pragma once

namespace glc {

struct DeliberateMistakes {
  // Phong shading only: the interpolated normal is used as it is, not renormalized (the spec
  // says nothing of per-fragment lighting; the reference's Phong renormalizes, render.cpp).
  bool unnormalized_interpolated_normal = false;
  // Normals transformed by the modelview's upper 3x3 M instead of the normal matrix
  // (M^-1)^T of spec 2.11.3; the two differ only under a non-uniform scale or shear.
  bool modelview_normal = false;
  // f_i of spec 2.14.1 taken as 1 always: the specular term is added also where n . VP_pli <= 0.
  bool specular_without_diffuse_gate = false;
  // The diffuse factor is n . VP_pli instead of spec 2.14.1's n (.) VP_pli = max(n . VP_pli, 0),
  // so a light behind the surface subtracts d_cm * d_cli; f_i still follows n . VP_pli > 0, and
  // the colour is still clamped to [0, 1] after the sum (spec 2.14.6).
  bool no_clamp = false;

  bool any() const {
    return unnormalized_interpolated_normal || modelview_normal || specular_without_diffuse_gate ||
           no_clamp;
  }
};

}  // namespace glc
