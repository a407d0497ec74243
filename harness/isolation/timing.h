// Timing renders: one warm-up render (library start-up, first-use allocation, the driver's
// first shader compile), then N timed ones, each timed as RenderResult::seconds reports it (the
// render itself, not the context's creation). Done in whichever process renders: this one for
// the reference, a worker for Mesa (isolated_render.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "harness/backends/backend.h"
#include "scene/image.h"
#include "scene/scene.h"

namespace glc {

struct FramebufferSize {
  int width = 0;
  int height = 0;
};

struct TimedRender {
  std::vector<double> seconds;           // each timed render in order, the warm-up left out
  std::optional<Image> image;            // the last render's
  std::optional<RenderFailure> failure;  // the first failure; then nothing else is set
  std::string renderer;
};

// A size replaces the framebuffer size; the projection stays as the case built it, so a size
// of another aspect ratio stretches the picture, as resizing a GL window without changing the
// projection does.
void apply_size(Scene& scene, const std::optional<FramebufferSize>& size);

// One warm-up and `repeat` timed renders by `backend` in this process. Stops at the first
// failure.
TimedRender time_renders(Backend& backend, const Scene& scene, int repeat);

}  // namespace glc
