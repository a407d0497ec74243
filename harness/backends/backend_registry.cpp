#include "harness/backends/backend.h"
#include "harness/backends/reference_backend.h"

namespace glc {

const std::vector<std::string>& known_backend_names() {
  static const std::vector<std::string> names = {
      "reference",    "reference-phong", "reference-float", "reference-phong-float",
      "osmesa",       "osmesa-softpipe", "egl",             "glsl-gouraud",
      "glsl-phong"};
  return names;
}

std::unique_ptr<Backend> make_backend(const std::string& name) {
  if (is_reference_backend(name)) return make_reference_backend(name);
  return nullptr;
}

}  // namespace glc
