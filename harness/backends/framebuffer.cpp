#include "harness/backends/framebuffer.h"

#include <cstdio>

namespace glc {

Framebuffer::Framebuffer(const GlApi& gl, int width, int height, FramebufferFormat format)
    : gl_(gl), width_(width), height_(height) {
  const bool rgba8 = format == FramebufferFormat::rgba8_depth_stencil;
  gl.glGenFramebuffers(1, &framebuffer_);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  gl.glGenRenderbuffers(1, &color_);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, color_);
  gl.glRenderbufferStorage(GL_RENDERBUFFER, rgba8 ? GL_RGBA8 : GL_RGBA32F, width, height);
  gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  if (rgba8) {
    gl.glGenRenderbuffers(1, &depth_stencil_);
    gl.glBindRenderbuffer(GL_RENDERBUFFER, depth_stencil_);
    gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
    gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                 depth_stencil_);
    gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                 depth_stencil_);
  }
  const GLenum status = gl.glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s framebuffer incomplete (0x%04x)",
                  rgba8 ? "RGBA8 + DEPTH24_STENCIL8" : "RGBA32F", status);
    error_ = buf;
  }
}

Framebuffer::~Framebuffer() {
  gl_.glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (depth_stencil_ != 0) gl_.glDeleteRenderbuffers(1, &depth_stencil_);
  gl_.glDeleteRenderbuffers(1, &color_);
  gl_.glDeleteFramebuffers(1, &framebuffer_);
}

Image Framebuffer::read() const {
  Image image(width_, height_);
  gl_.glFinish();
  gl_.glPixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba8.data());
  return image;
}

std::vector<float> Framebuffer::read_floats() const {
  std::vector<float> values(static_cast<std::size_t>(width_) * height_ * 4);
  gl_.glFinish();
  gl_.glPixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, values.data());
  return values;
}

}  // namespace glc
