// One interface for every way of turning a Scene into an Image (docs/architecture.md "backends/").
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scene/image.h"
#include "scene/scene.h"

namespace glc {

// A render that could not produce an image, told apart by kind so reports can order statuses
// (piglit: pass < warn < fail < timeout < crash; dEQP: NOT_SUPPORTED is its own status).
struct RenderFailure {
  enum class Kind { not_supported, gl_error, compile_error, crash, timeout, other } kind;
  std::string message;  // e.g. "glLightfv: GL_INVALID_VALUE", a shader log, the child's stderr
};

struct RenderResult {
  std::optional<Image> image;            // set on success
  std::optional<RenderFailure> failure;  // set otherwise
  std::string renderer;                  // GL_RENDERER, or "glconform reference (double)"
  std::string version;                   // GL_VERSION, or the glconform version
  double seconds = 0;                    // wall time of the render itself
};

class Backend {
 public:
  virtual ~Backend() = default;
  // The backend's name as docs/case-format.md lists it: reference, osmesa, glsl-phong...
  virtual std::string name() const = 0;
  virtual RenderResult render(const Scene& scene) = 0;
};

}  // namespace glc
