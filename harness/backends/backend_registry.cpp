#include "harness/backends/backend.h"
#include "harness/backends/mesa_backends.h"
#include "harness/backends/reference_backend.h"

namespace glc {

const std::vector<std::string>& known_backend_names() {
  static const std::vector<std::string> names = {"reference",
                                                 "reference-phong",
                                                 "reference-float",
                                                 "reference-phong-float",
                                                 "osmesa",
                                                 "osmesa-softpipe",
                                                 "egl",
                                                 "glsl-gouraud",
                                                 "glsl-phong"};
  return names;
}

std::unique_ptr<Backend> make_backend(const std::string& name) {
  if (is_reference_backend(name)) return make_reference_backend(name);
  if (name == "osmesa") return make_osmesa_backend(GalliumDriver::llvmpipe);
  if (name == "osmesa-softpipe") return make_osmesa_backend(GalliumDriver::softpipe);
  if (name == "egl") return make_egl_backend();
  if (name == "glsl-gouraud") return make_glsl_backend(BuiltinProgram::gouraud);
  if (name == "glsl-phong") return make_glsl_backend(BuiltinProgram::phong);
  if (auto paths = parse_user_glsl_name(name))
    return make_user_glsl_backend(paths->first, paths->second);
  return nullptr;
}

}  // namespace glc
