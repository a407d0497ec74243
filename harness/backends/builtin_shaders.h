// The built-in GLSL programs (harness/shaders/), embedded at build time.
#pragma once

#include <string>
#include <vector>

namespace glc {

struct ShaderFile {
  const char* name;  // file name under harness/shaders/, e.g. "gouraud.vert"
  const char* text;
};

const std::vector<ShaderFile>& builtin_shader_files();

// gouraud.vert/.frag and phong.vert/.frag implement the equation with ff_lighting.glsl;
// phong_builtins.vert/.frag are standalone and read the lighting through GLSL 1.20's built-in
// uniforms, the derived products included (harness/shaders/README.md).
enum class BuiltinProgram { gouraud, phong, phong_builtins };

struct ShaderPair {
  std::string vertex_name;
  std::string vertex;
  std::string fragment_name;
  std::string fragment;
};

// The program's two stages: for gouraud and phong each with ff_lighting.glsl inserted after its
// #version line, for phong_builtins as the files are.
ShaderPair builtin_program(BuiltinProgram program);

}  // namespace glc
