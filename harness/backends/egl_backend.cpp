#include "harness/backends/egl_context.h"
#include "harness/backends/gl_replay.h"
#include "harness/backends/mesa_backends.h"

namespace glc {
namespace {

class EglBackend final : public Backend {
 public:
  EglBackend(std::optional<int> device, SubmitPath submit) : device_(device), submit_(submit) {}

  std::string name() const override { return submit_name({"egl", submit_}); }

  RenderResult render(const Scene& scene) override {
    if (auto limit = fixed_function_limits(scene)) return failed_render(*limit);
    ContextOrFailure c = create_egl_context(device_);
    if (c.failure) return failed_render(*c.failure);
    return replay_scene(*c.context, scene, {}, submit_);
  }

 private:
  std::optional<int> device_;
  SubmitPath submit_;
};

}  // namespace

std::unique_ptr<Backend> make_egl_backend(std::optional<int> device, SubmitPath submit) {
  return std::make_unique<EglBackend>(device, submit);
}

}  // namespace glc
