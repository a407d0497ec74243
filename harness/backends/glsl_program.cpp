#include "harness/backends/glsl_program.h"

#include <list>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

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

ProgramOrFailure cached_program(const GlApi& gl, const ShaderPair& sources) {
  static std::mutex mutex;
  static std::list<std::pair<std::string, GLuint>> cache;  // most recently used first
  const std::string key = sources.vertex + '\0' + sources.fragment;
  const std::lock_guard<std::mutex> lock(mutex);
  for (auto it = cache.begin(); it != cache.end(); ++it) {
    if (it->first != key) continue;
    cache.splice(cache.begin(), cache, it);
    gl.glUseProgram(it->second);
    return {it->second, std::nullopt};
  }
  ProgramOrFailure built = build_program(gl, sources);
  if (built.failure) return built;
  cache.emplace_front(key, built.program);
  if (cache.size() > kMaxCachedPrograms) {
    gl.glDeleteProgram(cache.back().second);
    cache.pop_back();
  }
  return built;
}

}  // namespace glc
