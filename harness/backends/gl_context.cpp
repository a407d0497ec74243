#include "harness/backends/gl_context.h"

namespace glc {
namespace {

std::string gl_string(const GlApi& gl, GLenum name) {
  const GLubyte* s = gl.glGetString(name);
  return s == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(s));
}

}  // namespace

std::string GlContext::renderer() const {
  return gl_string(gl_, GL_RENDERER);
}
std::string GlContext::version() const {
  return gl_string(gl_, GL_VERSION);
}

std::optional<RenderFailure> GlContext::load_entry_points(GlProcLoader loader) {
  const std::string missing = load_gl_api(loader, gl_);
  if (missing.empty()) return std::nullopt;
  return RenderFailure{RenderFailure::Kind::not_supported,
                       "the context lacks the entry point " + missing};
}

}  // namespace glc
