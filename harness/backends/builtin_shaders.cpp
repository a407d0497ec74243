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

}  // namespace

ShaderPair builtin_program(BuiltinProgram program) {
  const std::string stem = program == BuiltinProgram::phong ? "phong" : "gouraud";
  return {stem + ".vert", with_lighting(file_text(stem + ".vert")), stem + ".frag",
          with_lighting(file_text(stem + ".frag"))};
}

}  // namespace glc
