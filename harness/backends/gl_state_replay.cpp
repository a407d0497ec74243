#include "harness/backends/gl_state_replay.h"

#include <array>

#include <glm/gtc/type_ptr.hpp>

namespace glc {
namespace {

std::array<float, 4> to_float(const glm::dvec4& v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z),
          static_cast<float>(v.w)};
}

std::array<float, 16> to_float(const glm::dmat4& m) {
  std::array<float, 16> out{};
  const double* column_major = glm::value_ptr(m);
  for (int i = 0; i < 16; ++i) out[i] = static_cast<float>(column_major[i]);
  return out;
}

GLenum gl_face(Face face) {
  switch (face) {
    case Face::front:
      return GL_FRONT;
    case Face::back:
      return GL_BACK;
    case Face::front_and_back:
      return GL_FRONT_AND_BACK;
  }
  return GL_FRONT_AND_BACK;
}

GLenum gl_color_material_mode(ColorMaterialMode mode) {
  switch (mode) {
    case ColorMaterialMode::emission:
      return GL_EMISSION;
    case ColorMaterialMode::ambient:
      return GL_AMBIENT;
    case ColorMaterialMode::diffuse:
      return GL_DIFFUSE;
    case ColorMaterialMode::specular:
      return GL_SPECULAR;
    case ColorMaterialMode::ambient_and_diffuse:
      return GL_AMBIENT_AND_DIFFUSE;
  }
  return GL_AMBIENT_AND_DIFFUSE;
}

void set_enabled(const GlApi& gl, GLenum capability, bool on) {
  on ? gl.glEnable(capability) : gl.glDisable(capability);
}

// Spec 2.14.1 (glLight): the position and spot direction are transformed by the modelview
// current at the call, so the one current at specification is loaded first.
void replay_light(const GlApi& gl, GLenum id, const Light& light) {
  gl.glLoadMatrixf(to_float(light.eye_from_specification).data());
  gl.glLightfv(id, GL_AMBIENT, to_float(light.ambient).data());
  gl.glLightfv(id, GL_DIFFUSE, to_float(light.diffuse).data());
  gl.glLightfv(id, GL_SPECULAR, to_float(light.specular).data());
  gl.glLightfv(id, GL_POSITION, to_float(light.position).data());
  const std::array<float, 4> direction = to_float(glm::dvec4(light.spot_direction, 0.0));
  gl.glLightfv(id, GL_SPOT_DIRECTION, direction.data());
  gl.glLightf(id, GL_SPOT_EXPONENT, static_cast<float>(light.spot_exponent));
  gl.glLightf(id, GL_SPOT_CUTOFF, static_cast<float>(light.spot_cutoff));
  gl.glLightf(id, GL_CONSTANT_ATTENUATION, static_cast<float>(light.constant_attenuation));
  gl.glLightf(id, GL_LINEAR_ATTENUATION, static_cast<float>(light.linear_attenuation));
  gl.glLightf(id, GL_QUADRATIC_ATTENUATION, static_cast<float>(light.quadratic_attenuation));
  set_enabled(gl, id, light.enabled);
}

void replay_material(const GlApi& gl, GLenum face, const Material& m) {
  gl.glMaterialfv(face, GL_AMBIENT, to_float(m.ambient).data());
  gl.glMaterialfv(face, GL_DIFFUSE, to_float(m.diffuse).data());
  gl.glMaterialfv(face, GL_SPECULAR, to_float(m.specular).data());
  gl.glMaterialfv(face, GL_EMISSION, to_float(m.emission).data());
  gl.glMaterialf(face, GL_SHININESS, static_cast<float>(m.shininess));
}

void replay_light_model(const GlApi& gl, const LightModel& model) {
  gl.glLightModelfv(GL_LIGHT_MODEL_AMBIENT, to_float(model.ambient).data());
  gl.glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, model.local_viewer ? GL_TRUE : GL_FALSE);
  gl.glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, model.two_side ? GL_TRUE : GL_FALSE);
  gl.glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL,
                   model.color_control == ColorControl::separate_specular_color
                       ? GL_SEPARATE_SPECULAR_COLOR
                       : GL_SINGLE_COLOR);
}

void replay_enables(const GlApi& gl, const FixedFunctionState& s) {
  set_enabled(gl, GL_LIGHTING, s.enable.lighting);
  set_enabled(gl, GL_NORMALIZE, s.enable.normalize);
  set_enabled(gl, GL_RESCALE_NORMAL, s.enable.rescale_normal);
  set_enabled(gl, GL_CULL_FACE, s.enable.cull_face);
  set_enabled(gl, GL_DEPTH_TEST, s.enable.depth_test);
  gl.glDepthFunc(GL_LESS);  // the GL default; cases do not change it
  gl.glShadeModel(s.shade_model == ShadeModel::flat ? GL_FLAT : GL_SMOOTH);
  gl.glFrontFace(s.front_face == FrontFace::cw ? GL_CW : GL_CCW);
  gl.glCullFace(gl_face(s.cull_face));
}

}  // namespace

void load_matrix(const GlApi& gl, GLenum mode, const glm::dmat4& m) {
  gl.glMatrixMode(mode);
  gl.glLoadMatrixf(to_float(m).data());
}

std::optional<RenderFailure> check_gl_error(const GlApi& gl, const std::string& what) {
  std::string errors;
  for (GLenum e = gl.glGetError(); e != GL_NO_ERROR; e = gl.glGetError())
    errors += (errors.empty() ? "" : ", ") + gl_error_name(e);
  if (errors.empty()) return std::nullopt;
  return RenderFailure{RenderFailure::Kind::gl_error, what + ": " + errors};
}

std::optional<RenderFailure> replay_state(const GlApi& gl, const FixedFunctionState& state) {
  gl.glMatrixMode(GL_MODELVIEW);
  for (int i = 0; i < kMaxLights; ++i) {
    replay_light(gl, GL_LIGHT0 + i, state.lights[i]);
    if (auto f = check_gl_error(gl, "glLightfv/glLightf(GL_LIGHT" + std::to_string(i) + ")"))
      return f;
  }
  // Colour material off while the materials are sent, so the colour of a previous draw cannot
  // overwrite them (spec 2.14.3); it is enabled again, tracking this draw's colours, below.
  gl.glDisable(GL_COLOR_MATERIAL);
  replay_material(gl, GL_FRONT, state.front_material);
  if (auto f = check_gl_error(gl, "glMaterialfv/glMaterialf(GL_FRONT)")) return f;
  replay_material(gl, GL_BACK, state.back_material);
  if (auto f = check_gl_error(gl, "glMaterialfv/glMaterialf(GL_BACK)")) return f;
  replay_light_model(gl, state.light_model);
  if (auto f = check_gl_error(gl, "glLightModel")) return f;
  gl.glColorMaterial(gl_face(state.color_material.face),
                     gl_color_material_mode(state.color_material.mode));
  set_enabled(gl, GL_COLOR_MATERIAL, state.enable.color_material);
  if (auto f = check_gl_error(gl, "glColorMaterial")) return f;
  replay_enables(gl, state);
  return check_gl_error(gl, "glEnable/glShadeModel/glFrontFace/glCullFace");
}

}  // namespace glc
