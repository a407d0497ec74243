#include "harness/backends/context_reuse.h"

#include <atomic>

namespace glc {
namespace {

std::atomic<bool> kept{false};

// The calls the reset needs beyond the replay's table (gl_api.h), fetched per call from the
// current context's loader: cheap next to a render, and never the wrong library's symbol.
struct ResetApi {
  decltype(&::glGetError) get_error = nullptr;
  decltype(&::glGetIntegerv) get_integerv = nullptr;
  decltype(&::glPushAttrib) push_attrib = nullptr;
  decltype(&::glPopAttrib) pop_attrib = nullptr;
  decltype(&::glPushClientAttrib) push_client_attrib = nullptr;
  decltype(&::glPopClientAttrib) pop_client_attrib = nullptr;
  decltype(&::glMatrixMode) matrix_mode = nullptr;
  decltype(&::glPopMatrix) pop_matrix = nullptr;
  decltype(&::glLoadIdentity) load_identity = nullptr;
  decltype(&::glActiveTexture) active_texture = nullptr;
  decltype(&::glUseProgram) use_program = nullptr;
  decltype(&::glBindFramebuffer) bind_framebuffer = nullptr;
  decltype(&::glBindRenderbuffer) bind_renderbuffer = nullptr;
  bool complete = false;

  explicit ResetApi(GlProcLoader loader) {
    complete =
        bind(loader, "glGetError", get_error) && bind(loader, "glGetIntegerv", get_integerv) &&
        bind(loader, "glPushAttrib", push_attrib) && bind(loader, "glPopAttrib", pop_attrib) &&
        bind(loader, "glPushClientAttrib", push_client_attrib) &&
        bind(loader, "glPopClientAttrib", pop_client_attrib) &&
        bind(loader, "glMatrixMode", matrix_mode) && bind(loader, "glPopMatrix", pop_matrix) &&
        bind(loader, "glLoadIdentity", load_identity) &&
        bind(loader, "glActiveTexture", active_texture) &&
        bind(loader, "glUseProgram", use_program) &&
        bind(loader, "glBindFramebuffer", bind_framebuffer) &&
        bind(loader, "glBindRenderbuffer", bind_renderbuffer);
  }

  template <typename F>
  static bool bind(GlProcLoader loader, const char* name, F& f) {
    f = reinterpret_cast<F>(loader(name));
    return f != nullptr;
  }

  int integer(GLenum name) const {
    GLint v = 0;
    get_integerv(name, &v);
    return v;
  }

  bool drain_errors() const {
    bool any = false;
    for (GLenum e = get_error(); e != GL_NO_ERROR; e = get_error()) any = true;
    return any;
  }

  // Identity at depth 1: the initial value of a matrix stack (spec 2.11.2).
  void reset_stack(GLenum mode, GLenum depth) const {
    matrix_mode(mode);
    for (int d = integer(depth); d > 1; --d) pop_matrix();
    load_identity();
  }
};

}  // namespace

void keep_contexts(bool on) {
  kept = on;
}

bool contexts_kept() {
  return kept;
}

void save_initial_state(GlProcLoader loader) {
  const ResetApi gl(loader);
  if (!gl.complete) return;
  gl.drain_errors();
  gl.push_attrib(GL_ALL_ATTRIB_BITS);
  gl.push_client_attrib(GL_CLIENT_ALL_ATTRIB_BITS);
}

bool restore_initial_state(GlProcLoader loader) {
  const ResetApi gl(loader);
  if (!gl.complete) return false;
  gl.drain_errors();  // the render's own errors were its to report
  gl.use_program(0);
  gl.bind_framebuffer(GL_FRAMEBUFFER, 0);
  gl.bind_renderbuffer(GL_RENDERBUFFER, 0);
  for (int d = gl.integer(GL_CLIENT_ATTRIB_STACK_DEPTH); d > 0; --d) gl.pop_client_attrib();
  for (int d = gl.integer(GL_ATTRIB_STACK_DEPTH); d > 0; --d) gl.pop_attrib();
  // The matrices are in no attribute group. The texture matrix is per texture unit.
  const int units = gl.integer(GL_MAX_TEXTURE_COORDS);
  for (int u = units - 1; u >= 0; --u) {
    gl.active_texture(static_cast<GLenum>(GL_TEXTURE0 + u));
    gl.reset_stack(GL_TEXTURE, GL_TEXTURE_STACK_DEPTH);
  }  // ends on unit 0, the initial active unit
  gl.reset_stack(GL_PROJECTION, GL_PROJECTION_STACK_DEPTH);
  gl.reset_stack(GL_MODELVIEW, GL_MODELVIEW_STACK_DEPTH);  // and the initial matrix mode
  return !gl.drain_errors();
}

}  // namespace glc
