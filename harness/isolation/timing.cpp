#include "harness/isolation/timing.h"

namespace glc {

void apply_size(Scene& scene, const std::optional<FramebufferSize>& size) {
  if (!size) return;
  scene.width = size->width;
  scene.height = size->height;
}

TimedRender time_renders(Backend& backend, const Scene& scene, int repeat) {
  TimedRender timed;
  for (int i = 0; i <= repeat; ++i) {
    RenderResult r = backend.render(scene);
    if (r.failure) {
      timed = TimedRender{};
      timed.failure = std::move(r.failure);
      return timed;
    }
    timed.renderer = r.renderer;
    if (i > 0) timed.seconds.push_back(r.seconds);  // render 0 is the warm-up
    timed.image = std::move(r.image);
  }
  return timed;
}

}  // namespace glc
