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

enum class BuiltinProgram { gouraud, phong };

struct ShaderPair {
  std::string vertex_name;
  std::string vertex;
  std::string fragment_name;
  std::string fragment;
};

// The program's two stages, each with ff_lighting.glsl inserted after its #version line.
ShaderPair builtin_program(BuiltinProgram program);

}  // namespace glc
