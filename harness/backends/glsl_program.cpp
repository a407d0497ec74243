#include "harness/backends/glsl_program.h"

#include <vector>

#include "reference_impl/state.h"

namespace glc {
namespace {

std::string shader_log(const GlApi& gl, GLuint shader) {
  GLint length = 0;
  gl.glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::vector<GLchar> log(static_cast<std::size_t>(length) + 1, '\0');
  gl.glGetShaderInfoLog(shader, length, nullptr, log.data());
  return log.data();
}

std::string program_log(const GlApi& gl, GLuint program) {
  GLint length = 0;
  gl.glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::vector<GLchar> log(static_cast<std::size_t>(length) + 1, '\0');
  gl.glGetProgramInfoLog(program, length, nullptr, log.data());
  return log.data();
}

// 0 and `error` set when the stage does not compile.
GLuint compile(const GlApi& gl, GLenum stage, const std::string& name, const std::string& text,
               std::string& error) {
  GLuint shader = gl.glCreateShader(stage);
  const GLchar* source = text.c_str();
  gl.glShaderSource(shader, 1, &source, nullptr);
  gl.glCompileShader(shader);
  GLint ok = GL_FALSE;
  gl.glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return shader;
  error = name + ": compile failed\n" + shader_log(gl, shader);
  gl.glDeleteShader(shader);
  return 0;
}

RenderFailure compile_error(std::string message) {
  return RenderFailure{RenderFailure::Kind::compile_error, std::move(message)};
}

}  // namespace

ProgramOrFailure build_program(const GlApi& gl, const ShaderPair& sources) {
  std::string error;
  const GLuint vertex = compile(gl, GL_VERTEX_SHADER, sources.vertex_name, sources.vertex, error);
  if (vertex == 0) return {0, compile_error(error)};
  const GLuint fragment =
      compile(gl, GL_FRAGMENT_SHADER, sources.fragment_name, sources.fragment, error);
  if (fragment == 0) {
    gl.glDeleteShader(vertex);
    return {0, compile_error(error)};
  }
  const GLuint program = gl.glCreateProgram();
  gl.glAttachShader(program, vertex);
  gl.glAttachShader(program, fragment);
  gl.glLinkProgram(program);
  gl.glDeleteShader(vertex);  // flagged for deletion; they live as long as the program
  gl.glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  gl.glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = program_log(gl, program);
    gl.glDeleteProgram(program);
    return {0, compile_error(sources.vertex_name + " + " + sources.fragment_name +
                             ": link failed\n" + log)};
  }
  gl.glUseProgram(program);
  return {program, std::nullopt};
}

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
int face_code(Face face) { return face == Face::front ? 0 : face == Face::back ? 1 : 2; }

int mode_code(ColorMaterialMode mode) {
  switch (mode) {
    case ColorMaterialMode::emission: return 0;
    case ColorMaterialMode::ambient: return 1;
    case ColorMaterialMode::diffuse: return 2;
    case ColorMaterialMode::specular: return 3;
    case ColorMaterialMode::ambient_and_diffuse: return 4;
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
