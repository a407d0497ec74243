// A current GL context with its entry points, whichever library made it (OSMesa or EGL). The
// replay (gl_replay.h) only ever sees this interface.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "harness/backends/backend.h"
#include "harness/backends/gl_api.h"

namespace glc {

class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  const GlApi& gl() const { return gl_; }
  std::string renderer() const;  // GL_RENDERER
  std::string version() const;   // GL_VERSION

 protected:
  GlContext() = default;
  // Call once the context is current; a failure names the missing entry point.
  std::optional<RenderFailure> load_entry_points(GlProcLoader loader);

 private:
  GlApi gl_;
};

// Exactly one of the two is set.
struct ContextOrFailure {
  std::unique_ptr<GlContext> context;
  std::optional<RenderFailure> failure;
};

inline ContextOrFailure context_failure(RenderFailure::Kind kind, std::string message) {
  return {nullptr, RenderFailure{kind, std::move(message)}};
}

}  // namespace glc
