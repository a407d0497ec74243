#include "harness/backends/egl_context.h"
#include "harness/backends/gl_replay.h"
#include "harness/backends/mesa_backends.h"

namespace glc {
namespace {

class EglBackend final : public Backend {
 public:
  explicit EglBackend(std::optional<int> device) : device_(device) {}

  std::string name() const override { return "egl"; }

  RenderResult render(const Scene& scene) override {
    if (auto limit = fixed_function_limits(scene)) return failed_render(*limit);
    ContextOrFailure c = create_egl_context(device_);
    if (c.failure) return failed_render(*c.failure);
    return replay_scene(*c.context, scene);
  }

 private:
  std::optional<int> device_;
};

}  // namespace

std::unique_ptr<Backend> make_egl_backend(std::optional<int> device) {
  return std::make_unique<EglBackend>(device);
}

}  // namespace glc
