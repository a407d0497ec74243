#include "harness/view/view_window.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#define GL_GLEXT_PROTOTYPES  // declarations only, for decltype below
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdlib>

#ifdef GLC_ADDRESS_SANITIZER
#include <dlfcn.h>
#include <link.h>

#include <cstring>
#endif

namespace glc {

// The few GL calls the window makes, taken from its own context through glfwGetProcAddress,
// so that they can never reach libOSMesa's gl* symbols (gl_api.h explains the hazard).
// clang-format off
#define GLC_VIEW_GL_FUNCTIONS(X)                  \
  X(glViewport) X(glClearColor) X(glClear)        \
  X(glDisable) X(glWindowPos2i) X(glPixelStorei)  \
  X(glDrawPixels) X(glReadBuffer) X(glReadPixels)
// clang-format on

struct ViewWindow::Gl {
#define GLC_VIEW_GL_MEMBER(name) decltype(&::name) name = nullptr;
  GLC_VIEW_GL_FUNCTIONS(GLC_VIEW_GL_MEMBER)
#undef GLC_VIEW_GL_MEMBER
};

namespace {

std::string g_glfw_error;  // GLFW reports errors through a callback without a user pointer

void remember_error(int, const char* description) {
  g_glfw_error = description;
}

#ifdef GLC_ADDRESS_SANITIZER
// GLX loads a Mesa DRI driver (swrast_dri.so under Xvfb) for the window's context and unloads
// it in glfwTerminate. What the driver keeps in its own globals is reachable until then and
// unreachable after, so LeakSanitizer reports it at exit, with frames that read as another
// module's because the driver is gone. In a build with AddressSanitizer the window keeps every
// loaded *_dri.so resident (RTLD_NODELETE), so that the leak check sees the driver's memory
// as the reachable memory it is, and still checks everything else
// (docs/fuzzing-and-sanitizers.md).
int keep_dri_module(dl_phdr_info* info, std::size_t, void*) {
  const char* name = info->dlpi_name;
  const std::size_t n = std::strlen(name);
  constexpr std::size_t suffix = sizeof("_dri.so") - 1;
  if (n > suffix && std::strcmp(name + n - suffix, "_dri.so") == 0)
    dlopen(name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
  return 0;
}
#endif

bool set(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0';
}

}  // namespace

bool has_display() {
  return set("DISPLAY") || set("WAYLAND_DISPLAY");
}

ViewWindow::ViewWindow(int width, int height, const std::string& title) : title_(title) {
  glfwSetErrorCallback(remember_error);
  if (!has_display()) throw NoDisplay("no display (set DISPLAY or run under xvfb-run)");
  if (!glfwInit()) throw NoDisplay("no display: GLFW cannot start: " + g_glfw_error);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  // Alpha too, so that the screenshot keeps the image's alpha (a case's clear colour defaults
  // to GL's (0, 0, 0, 0)) instead of reading back 1 from a buffer without it.
  glfwWindowHint(GLFW_ALPHA_BITS, 8);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw NoDisplay("no OpenGL window on this display: " + g_glfw_error);
  }
  glfwMakeContextCurrent(window_);
#ifdef GLC_ADDRESS_SANITIZER
  dl_iterate_phdr(keep_dri_module, nullptr);
#endif
  gl_ = new Gl;
  bool complete = true;
#define GLC_VIEW_GL_LOAD(name)                                                  \
  gl_->name = reinterpret_cast<decltype(gl_->name)>(glfwGetProcAddress(#name)); \
  complete = complete && gl_->name != nullptr;
  GLC_VIEW_GL_FUNCTIONS(GLC_VIEW_GL_LOAD)
#undef GLC_VIEW_GL_LOAD
  if (!complete) {
    delete gl_;
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw NoDisplay("the window's GL context lacks glDrawPixels or glWindowPos2i");
  }
  gl_->glDisable(GL_DITHER);  // dithering may alter exact 8-bit values (spec 4.1.9)
  gl_->glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl_->glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glfwSwapInterval(1);
}

ViewWindow::~ViewWindow() {
  delete gl_;
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void ViewWindow::set_title(const std::string& title) {
  if (title == title_) return;
  title_ = title;
  glfwSetWindowTitle(window_, title.c_str());
}

void ViewWindow::draw(const Image& image) {
  int w = 0, h = 0;
  glfwGetWindowSize(window_, &w, &h);
  if (w != image.width || h != image.height) glfwSetWindowSize(window_, image.width, image.height);
  glfwGetFramebufferSize(window_, &w, &h);
  gl_->glViewport(0, 0, w, h);
  gl_->glClearColor(0.25f, 0.25f, 0.25f, 1);
  gl_->glClear(GL_COLOR_BUFFER_BIT);
  gl_->glWindowPos2i(0, 0);
  gl_->glDrawPixels(image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba8.data());
  width_ = image.width;
  height_ = image.height;
}

Image ViewWindow::read_back() const {
  Image image(width_, height_);
  gl_->glReadBuffer(GL_BACK);
  gl_->glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba8.data());
  return image;
}

void ViewWindow::present() {
  glfwSwapBuffers(window_);
}

}  // namespace glc
