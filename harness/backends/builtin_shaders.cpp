#include "harness/backends/builtin_shaders.h"

#include <stdexcept>

namespace glc {
namespace {

std::string file_text(const std::string& name) {
  for (const ShaderFile& f : builtin_shader_files())
    if (name == f.name) return f.text;
  throw std::logic_error("harness/shaders/" + name + " was not embedded");
}

// The shared lighting code goes after the #version line (which must come first); #line keeps
// compile logs pointing at lines of the stage's own file.
std::string with_lighting(const std::string& stage_text) {
  const std::size_t end_of_version = stage_text.find('\n') + 1;
  return stage_text.substr(0, end_of_version) + "#line 1 1\n" + file_text("ff_lighting.glsl") +
         "#line 2 0\n" + stage_text.substr(end_of_version);
}

// The program's two files under harness/shaders/ are STEM.vert and STEM.frag.
std::string file_stem(BuiltinProgram program) {
  switch (program) {
    case BuiltinProgram::gouraud:
      return "gouraud";
    case BuiltinProgram::phong:
      return "phong";
    case BuiltinProgram::phong_builtins:
      return "phong_builtins";
  }
  throw std::logic_error("no such built-in program");
}

}  // namespace

ShaderPair builtin_program(BuiltinProgram program) {
  const std::string stem = file_stem(program);
  // phong_builtins reads the lighting through GLSL's built-ins itself: nothing is inserted.
  const auto stage = [program](const std::string& name) {
    return program == BuiltinProgram::phong_builtins ? file_text(name)
                                                     : with_lighting(file_text(name));
  };
  return {stem + ".vert", stage(stem + ".vert"), stem + ".frag", stage(stem + ".frag")};
}

}  // namespace glc
