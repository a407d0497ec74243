// The Mesa backends in this process on Scenes built in code: closed-form colours, agreement of
// the GL replay across contexts and with the GLSL copy of the equation, failures named.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "harness/backends/dynamic_library.h"
#include "harness/backends/mesa_backends.h"
#include "harness/backends/test_images.h"
#include "harness/backends/test_scenes.h"

namespace glc {
namespace {

using testing::lit_sphere_scene;
using testing::quad_scene;

using testing::difference;
using testing::Difference;
using testing::rendered;

std::vector<std::unique_ptr<Backend>> llvmpipe_backends() {
  std::vector<std::unique_ptr<Backend>> b;
  b.push_back(make_osmesa_backend(GalliumDriver::llvmpipe));
  b.push_back(make_egl_backend());
  b.push_back(make_glsl_backend(BuiltinProgram::gouraud));
  b.push_back(make_glsl_backend(BuiltinProgram::phong));
  b.push_back(make_glsl_backend(BuiltinProgram::phong_builtins));
  return b;
}

// Every pixel equals `expected` (RGBA8).
void require_uniform(const Image& image, std::array<int, 4> expected) {
  int wrong = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < 4; ++c) wrong += image.pixel(x, y)[c] != expected[c];
  const std::uint8_t* p = image.pixel(image.width / 2, image.height / 2);
  INFO("expected (" << expected[0] << ", " << expected[1] << ", " << expected[2] << ", "
                    << expected[3] << "), centre pixel (" << int(p[0]) << ", " << int(p[1]) << ", "
                    << int(p[2]) << ", " << int(p[3]) << ")");
  CHECK(wrong == 0);
}

int to_byte(double c) {
  return static_cast<int>(std::lround(std::clamp(c, 0.0, 1.0) * 255));
}

TEST_CASE("a quad lit at 54.7 degrees has the closed-form diffuse colour on every backend") {
  // Spec 2.14.1 with one directional light: c = a_cm a_cs + (n . VP) d_cm d_cl, here
  // 0.2 * 0.2 + (1/sqrt 3) d_cm.
  const glm::dvec3 light = glm::normalize(glm::dvec3(1, 1, 1));
  const Rgba diffuse(0.8, 0.5, 0.2, 1);
  const double n_dot_VP = light.z;
  const std::array<int, 4> expected = {to_byte(0.04 + n_dot_VP * 0.8),
                                       to_byte(0.04 + n_dot_VP * 0.5),
                                       to_byte(0.04 + n_dot_VP * 0.2), 255};
  REQUIRE(expected == std::array<int, 4>{128, 84, 40, 255});
  for (auto& backend : llvmpipe_backends()) {
    INFO(backend->name());
    require_uniform(rendered(*backend, quad_scene(light, diffuse)), expected);
  }
}

TEST_CASE("a back-facing quad is lit with -n only under the two-sided light model") {
  // Spec 2.14.1: back colours use -n. The light faces the quad's normal: one-sided lighting
  // gives the front colour 0.04 + 0.8 (214); two-sided gives the back colour, unlit: 0.04 (10).
  for (const bool two_side : {false, true}) {
    Scene scene = quad_scene({0, 0, 1}, {0.8, 0.8, 0.8, 1}, true);
    scene.draws[0].state.light_model.two_side = two_side;
    const int c = two_side ? 10 : 214;
    for (auto& backend : llvmpipe_backends()) {
      INFO(backend->name() << ", two_side " << two_side);
      require_uniform(rendered(*backend, scene), {c, c, c, 255});
    }
  }
}

TEST_CASE("the lit sphere: OSMesa and EGL identical and the GLSL equation within 1 LSB of Mesa") {
  const Scene scene = lit_sphere_scene();
  const Image osmesa = rendered(*make_osmesa_backend(GalliumDriver::llvmpipe), scene);
  const Image egl = rendered(*make_egl_backend(), scene);
  const Image gouraud = rendered(*make_glsl_backend(BuiltinProgram::gouraud), scene);
  int lit = 0;
  for (std::size_t p = 0; p < osmesa.rgba8.size(); p += 4) lit += osmesa.rgba8[p] > 40;
  INFO("pixels brighter than 40 in red: " << lit << " of " << scene.width * scene.height);
  CHECK(lit > scene.width * scene.height / 3);  // the sphere is there and lit
  const Difference to_egl = difference(osmesa, egl);
  CHECK(to_egl.max == 0);
  const Difference to_gouraud = difference(osmesa, gouraud);
  INFO("glsl-gouraud vs osmesa: " << to_gouraud.pixels << " pixels differ, max " << to_gouraud.max
                                  << " LSB");
  // Measured: 0 pixels at 32 x 32; docs/mesa-notes.md measured 1 pixel by 1 at 256 x 256 (float
  // evaluation order of Mesa's fixed-function program against the shader's).
  CHECK(to_gouraud.max <= 1);
  CHECK(to_gouraud.pixels <= 2);
}

TEST_CASE("a value GL rejects fails the render with the call and the GL error named") {
  Scene scene = quad_scene({0, 0, 1}, {0.8, 0.8, 0.8, 1});
  scene.draws[0].state.front_material.shininess = 200;  // spec 2.14.1: [0, 128]
  for (auto& backend : llvmpipe_backends()) {
    const RenderResult r = backend->render(scene);
    INFO(backend->name() << ": " << (r.failure ? r.failure->message : std::string("rendered")));
    REQUIRE(r.failure.has_value());
    CHECK(r.failure->kind == RenderFailure::Kind::gl_error);
    CHECK(r.failure->message == "glMaterialfv/glMaterialf(GL_FRONT): GL_INVALID_VALUE");
    CHECK_FALSE(r.image.has_value());
  }
}

TEST_CASE("the reflection-vector specular term is not supported by GL's fixed function") {
  Scene scene = quad_scene({0, 0, 1}, {0.8, 0.8, 0.8, 1});
  scene.draws[0].specular_model = SpecularModel::reflection;
  for (auto& backend : llvmpipe_backends()) {
    const RenderResult r = backend->render(scene);
    INFO(backend->name());
    REQUIRE(r.failure.has_value());
    CHECK(r.failure->kind == RenderFailure::Kind::not_supported);
  }
}

struct TempFiles {
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("glc-shaders-" + std::to_string(getpid()));
  TempFiles() { std::filesystem::create_directories(dir); }
  ~TempFiles() { std::filesystem::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
};

TEST_CASE("a user shader pair is rendered and its compile log or missing file reported") {
  const TempFiles files;
  const std::string vert = files.write("ok.vert",
                                       "#version 120\nvoid main() { gl_Position = ftransform(); "
                                       "gl_FrontColor = vec4(1.0, 0.0, 0.0, 1.0); }\n");
  const std::string frag =
      files.write("ok.frag", "#version 120\nvoid main() { gl_FragColor = gl_Color; }\n");
  const std::string broken =
      files.write("broken.frag", "#version 120\nvoid main() { gl_FragColor = undeclared; }\n");
  const Scene scene = quad_scene({0, 0, 1}, {0.8, 0.8, 0.8, 1});

  require_uniform(rendered(*make_user_glsl_backend(vert, frag), scene), {255, 0, 0, 255});

  const RenderResult bad = make_user_glsl_backend(vert, broken)->render(scene);
  REQUIRE(bad.failure.has_value());
  INFO(bad.failure->message);
  CHECK(bad.failure->kind == RenderFailure::Kind::compile_error);
  CHECK(bad.failure->message.find(broken + ": compile failed") == 0);
  CHECK(bad.failure->message.find("undeclared") != std::string::npos);  // the compiler's log
  CHECK(bad.renderer.rfind("llvmpipe", 0) == 0);

  const RenderResult missing = make_user_glsl_backend(vert, "no/such.frag")->render(scene);
  REQUIRE(missing.failure.has_value());
  CHECK(missing.failure->message == "cannot read shader file 'no/such.frag'");
}

TEST_CASE("softpipe after llvmpipe in one process is refused with the reason and not mislabelled") {
  // Gallium reads GALLIUM_DRIVER once per process (docs/mesa-notes.md): the second driver cannot be
  // had here, and must not be reported as if it had rendered.
  rendered(*make_osmesa_backend(GalliumDriver::llvmpipe), quad_scene({0, 0, 1}, {1, 1, 1, 1}));
  const RenderResult r =
      make_osmesa_backend(GalliumDriver::softpipe)->render(quad_scene({0, 0, 1}, {1, 1, 1, 1}));
  REQUIRE(r.failure.has_value());
  INFO(r.failure->message);
  CHECK(r.failure->kind == RenderFailure::Kind::not_supported);
  CHECK(r.failure->message.find("once per process") != std::string::npos);
}

TEST_CASE("a missing library or device is a reason and never a crash") {
  const DynamicLibrary missing({"libglconform-no-such-library.so.1"});
  CHECK_FALSE(missing.loaded());
  CHECK(missing.error().find("libglconform-no-such-library.so.1") != std::string::npos);
  CHECK(missing.symbol("anything") == nullptr);

  const Scene scene = quad_scene({0, 0, 1}, {0.8, 0.8, 0.8, 1});
  const RenderResult device0 = make_egl_backend(0)->render(scene);
  INFO((device0.failure ? device0.failure->message : device0.renderer));
  CHECK(device0.image.has_value());  // every EGL_EXT_device_enumeration lists at least one
  const RenderResult absent = make_egl_backend(99)->render(scene);
  REQUIRE(absent.failure.has_value());
  CHECK(absent.failure->kind == RenderFailure::Kind::not_supported);
  CHECK(absent.failure->message.rfind("no EGL device 99 (this machine has ", 0) == 0);
}

}  // namespace
}  // namespace glc
