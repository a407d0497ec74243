// The framebuffer object every Mesa backend renders into: RGBA8 colour and 24-bit depth with
// 8-bit stencil. Window buffers rasterize mirrored relative to FBOs in Mesa, so using an FBO
// everywhere keeps OSMesa and EGL bit-identical (docs/mesa-notes.md "Pixels").
#pragma once

#include <string>

#include "harness/backends/gl_api.h"
#include "scene/image.h"

namespace glc {

class Framebuffer {
 public:
  // Creates and binds it; check error() before drawing.
  Framebuffer(const GlApi& gl, int width, int height);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  const std::string& error() const { return error_; }  // "" when complete

  // glReadPixels of the whole colour buffer: bottom row first, which is Image's GL window order.
  Image read() const;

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
