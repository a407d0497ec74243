#include "harness/backends/gl_replay.h"
#include "harness/backends/mesa_backends.h"

namespace glc {
namespace {

class OsmesaBackend final : public Backend {
 public:
  explicit OsmesaBackend(GalliumDriver driver) : driver_(driver) {}

  std::string name() const override {
    return driver_ == GalliumDriver::softpipe ? "osmesa-softpipe" : "osmesa";
  }

  RenderResult render(const Scene& scene) override {
    if (auto limit = fixed_function_limits(scene)) return failed_render(*limit);
    ContextOrFailure c = create_osmesa_context(driver_, scene.width, scene.height);
    if (c.failure) return failed_render(*c.failure);
    return replay_scene(*c.context, scene);
  }

 private:
  GalliumDriver driver_;
};

}  // namespace

std::unique_ptr<Backend> make_osmesa_backend(GalliumDriver driver) {
  return std::make_unique<OsmesaBackend>(driver);
}

}  // namespace glc
