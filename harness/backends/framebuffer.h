// The framebuffer object every Mesa backend renders into: RGBA8 colour and 24-bit depth with
// 8-bit stencil (or a float colour buffer alone, FramebufferFormat). Window buffers rasterize
// mirrored relative to FBOs in Mesa, so using an FBO everywhere keeps OSMesa and EGL bit-identical
// (docs/mesa-notes.md "Pixels").
#pragma once

#include <string>
#include <vector>

#include "harness/backends/gl_api.h"
#include "scene/image.h"

namespace glc {

// What the colour attachment holds: RGBA8 with a depth and stencil buffer, as every render; or
// GL_RGBA32F alone, for the built-in state probe (harness/builtins/), whose floats must come
// back unchanged and whose points must all pass the depth test.
enum class FramebufferFormat { rgba8_depth_stencil, rgba32f };

class Framebuffer {
 public:
  // Creates and binds it; check error() before drawing.
  Framebuffer(const GlApi& gl, int width, int height,
              FramebufferFormat format = FramebufferFormat::rgba8_depth_stencil);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  const std::string& error() const { return error_; }  // "" when complete

  // glReadPixels of the whole colour buffer: bottom row first, which is Image's GL window order.
  Image read() const;
  // The same as GL_FLOAT, four per pixel (for rgba32f).
  std::vector<float> read_floats() const;

 private:
  const GlApi& gl_;
  int width_;
  int height_;
  GLuint framebuffer_ = 0;
  GLuint color_ = 0;
  GLuint depth_stencil_ = 0;
  std::string error_;
};

}  // namespace glc
