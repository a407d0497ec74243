#include "harness/backends/gl_api.h"

#include <cstdio>

namespace glc {
namespace {

template <typename Fn>
bool load_one(GlProcLoader loader, const char* name, Fn& fn) {
  fn = reinterpret_cast<Fn>(loader(name));
  if (fn == nullptr) {
    // EXT_framebuffer_object names the same calls with an EXT suffix and the same signatures.
    const std::string ext = std::string(name) + "EXT";
    fn = reinterpret_cast<Fn>(loader(ext.c_str()));
  }
  return fn != nullptr;
}

}  // namespace

std::string load_gl_api(GlProcLoader loader, GlApi& api) {
#define GLC_GL_LOAD(name) \
  if (!load_one(loader, #name, api.name)) return #name;
  GLC_GL_FUNCTIONS(GLC_GL_LOAD)
#undef GLC_GL_LOAD
  return "";
}

std::string gl_error_name(GLenum error) {
  switch (error) {
    case GL_NO_ERROR:
      return "GL_NO_ERROR";
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW:
      return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW:
      return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    default:
      break;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "GL error 0x%04x", error);
  return buf;
}

}  // namespace glc
