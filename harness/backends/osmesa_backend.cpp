#include "harness/backends/gl_replay.h"
#include "harness/backends/mesa_backends.h"

namespace glc {
namespace {

class OsmesaBackend final : public Backend {
 public:
  OsmesaBackend(GalliumDriver driver, SubmitPath submit) : driver_(driver), submit_(submit) {}

  std::string name() const override {
    return submit_name(
        {driver_ == GalliumDriver::softpipe ? "osmesa-softpipe" : "osmesa", submit_});
  }

  RenderResult render(const Scene& scene) override {
    if (auto limit = fixed_function_limits(scene)) return failed_render(*limit);
    ContextOrFailure c = create_osmesa_context(driver_, scene.width, scene.height);
    if (c.failure) return failed_render(*c.failure);
    return replay_scene(*c.context, scene, {}, submit_);
  }

 private:
  GalliumDriver driver_;
  SubmitPath submit_;
};

}  // namespace

std::unique_ptr<Backend> make_osmesa_backend(GalliumDriver driver, SubmitPath submit) {
  return std::make_unique<OsmesaBackend>(driver, submit);
}

}  // namespace glc
