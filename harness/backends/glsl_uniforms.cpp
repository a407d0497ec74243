#include "harness/backends/glsl_uniforms.h"

#include <string>

namespace glc {
namespace {

void set_bool(const GlApi& gl, GLuint program, const std::string& name, bool value) {
  const GLint location = gl.glGetUniformLocation(program, name.c_str());
  if (location >= 0) gl.glUniform1i(location, value ? 1 : 0);
}

void set_int(const GlApi& gl, GLuint program, const char* name, int value) {
  const GLint location = gl.glGetUniformLocation(program, name);
  if (location >= 0) gl.glUniform1i(location, value);
}

// The encodings ff_lighting.glsl documents.
int face_code(Face face) {
  return face == Face::front ? 0 : face == Face::back ? 1 : 2;
}

int mode_code(ColorMaterialMode mode) {
  switch (mode) {
    case ColorMaterialMode::emission:
      return 0;
    case ColorMaterialMode::ambient:
      return 1;
    case ColorMaterialMode::diffuse:
      return 2;
    case ColorMaterialMode::specular:
      return 3;
    case ColorMaterialMode::ambient_and_diffuse:
      return 4;
  }
  return 4;
}

}  // namespace

void set_state_uniforms(const GlApi& gl, GLuint program, const FixedFunctionState& s) {
  set_bool(gl, program, "glc_lighting", s.enable.lighting);
  for (int i = 0; i < kMaxLights; ++i)
    set_bool(gl, program, "glc_light_enabled[" + std::to_string(i) + "]", s.lights[i].enabled);
  set_bool(gl, program, "glc_local_viewer", s.light_model.local_viewer);
  set_bool(gl, program, "glc_two_side", s.light_model.two_side);
  set_bool(gl, program, "glc_separate_specular",
           s.light_model.color_control == ColorControl::separate_specular_color);
  set_bool(gl, program, "glc_normalize", s.enable.normalize);
  set_bool(gl, program, "glc_rescale_normal", s.enable.rescale_normal);
  set_bool(gl, program, "glc_color_material", s.enable.color_material);
  set_int(gl, program, "glc_color_material_face", face_code(s.color_material.face));
  set_int(gl, program, "glc_color_material_mode", mode_code(s.color_material.mode));
  // Per-vertex two-sided lighting picks gl_BackColor only with this enable (GLSL 1.20, 7.6).
  s.light_model.two_side ? gl.glEnable(GL_VERTEX_PROGRAM_TWO_SIDE)
                         : gl.glDisable(GL_VERTEX_PROGRAM_TWO_SIDE);
}

}  // namespace glc
