#include <fstream>
#include <sstream>
#include <stdexcept>

#include "harness/backends/gl_replay.h"
#include "harness/backends/glsl_program.h"
#include "harness/backends/glsl_uniforms.h"
#include "harness/backends/mesa_backends.h"
#include "scene/backend_names.h"

namespace glc {
namespace {

// Where a backend's two shader stages come from.
using ShaderSource = std::function<std::optional<ShaderPair>(std::string& error)>;

class GlslBackend final : public Backend {
 public:
  GlslBackend(std::string name, ShaderSource source, bool fixed_function_equation)
      : name_(std::move(name)),
        source_(std::move(source)),
        fixed_function_equation_(fixed_function_equation) {}

  std::string name() const override { return name_; }

  RenderResult render(const Scene& scene) override {
    using Kind = RenderFailure::Kind;
    if (fixed_function_equation_)
      if (auto limit = fixed_function_limits(scene)) return failed_render(*limit);
    std::string error;
    const std::optional<ShaderPair> sources = source_(error);
    if (!sources) return failed_render({Kind::other, error});
    // A fresh context per render, sharing its programs with the process's earlier renders: the
    // state is the GL's defaults, the compiled program is reused (docs/workers.md).
    ContextOrFailure c =
        create_osmesa_context(GalliumDriver::llvmpipe, scene.width, scene.height, true);
    if (c.failure) return failed_render(*c.failure);
    const GlApi& gl = c.context->gl();
    const ProgramOrFailure program = cached_program(gl, *sources);
    if (program.failure)
      return failed_render(*program.failure, c.context->renderer(), c.context->version());
    RenderResult result = replay_scene(*c.context, scene, [&](const GlApi& api, const Draw& d) {
      set_state_uniforms(api, program.program, d.state);
    });
    gl.glUseProgram(0);
    return result;
  }

 private:
  std::string name_;
  ShaderSource source_;
  bool fixed_function_equation_;  // the built-in programs implement only GL's equation
};

std::optional<std::string> read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The catalog's name of each built-in program (harness/backends/catalog.cpp).
std::string builtin_backend_name(BuiltinProgram program) {
  switch (program) {
    case BuiltinProgram::gouraud:
      return "glsl-gouraud";
    case BuiltinProgram::phong:
      return "glsl-phong";
    case BuiltinProgram::phong_builtins:
      return "glsl-phong-builtins";
  }
  throw std::logic_error("no such built-in program");
}

}  // namespace

std::unique_ptr<Backend> make_glsl_backend(BuiltinProgram program) {
  const std::string name = builtin_backend_name(program);
  return std::make_unique<GlslBackend>(
      name, [program](std::string&) { return std::optional(builtin_program(program)); }, true);
}

std::unique_ptr<Backend> make_user_glsl_backend(const std::string& vertex_path,
                                                const std::string& fragment_path) {
  auto source = [=](std::string& error) -> std::optional<ShaderPair> {
    const std::optional<std::string> vertex = read_text(vertex_path);
    const std::optional<std::string> fragment = read_text(fragment_path);
    if (!vertex || !fragment) {
      error = "cannot read shader file '" + (vertex ? fragment_path : vertex_path) + "'";
      return std::nullopt;
    }
    return ShaderPair{vertex_path, *vertex, fragment_path, *fragment};
  };
  return std::make_unique<GlslBackend>(user_shader_name({vertex_path, fragment_path}), source,
                                       false);
}

}  // namespace glc
