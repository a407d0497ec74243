// Error conformance: every value the case loader rejects with a GL error's name is issued to
// Mesa with the GL call it stands for, and Mesa must raise that same error; the boundary values
// the loader accepts must raise none (spec 2.14.1, glLight and glMaterial).
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "harness/backends/catalog.h"
#include "harness/backends/osmesa_context.h"
#include "harness/case/load_case.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

struct Probe {
  const char* yaml_lights;  // the `lights:` / `material:` part of a case
  GLenum light_or_face;     // the first argument of glLightf / glMaterialf
  GLenum pname;
  float value;
  GLenum expected;  // GL_NO_ERROR for accepted values
};

// One light (or the material) with one parameter set; the rest of the case is fixed.
const Probe kProbes[] = {
    {"material: {shininess: 129}", GL_FRONT, GL_SHININESS, 129, GL_INVALID_VALUE},
    {"material: {shininess: -1}", GL_FRONT, GL_SHININESS, -1, GL_INVALID_VALUE},
    {"material: {shininess: 128}", GL_FRONT, GL_SHININESS, 128, GL_NO_ERROR},
    {"material: {shininess: 0}", GL_FRONT, GL_SHININESS, 0, GL_NO_ERROR},
    {"lights: [{index: 0, spot_exponent: 128.5}]", GL_LIGHT0, GL_SPOT_EXPONENT, 128.5f,
     GL_INVALID_VALUE},
    {"lights: [{index: 0, spot_exponent: -0.5}]", GL_LIGHT0, GL_SPOT_EXPONENT, -0.5f,
     GL_INVALID_VALUE},
    {"lights: [{index: 0, spot_exponent: 128}]", GL_LIGHT0, GL_SPOT_EXPONENT, 128, GL_NO_ERROR},
    {"lights: [{index: 0, spot_cutoff: 90.5}]", GL_LIGHT0, GL_SPOT_CUTOFF, 90.5f, GL_INVALID_VALUE},
    {"lights: [{index: 0, spot_cutoff: 179.9}]", GL_LIGHT0, GL_SPOT_CUTOFF, 179.9f,
     GL_INVALID_VALUE},
    {"lights: [{index: 0, spot_cutoff: -1}]", GL_LIGHT0, GL_SPOT_CUTOFF, -1, GL_INVALID_VALUE},
    {"lights: [{index: 0, spot_cutoff: 181}]", GL_LIGHT0, GL_SPOT_CUTOFF, 181, GL_INVALID_VALUE},
    {"lights: [{index: 0, spot_cutoff: 0}]", GL_LIGHT0, GL_SPOT_CUTOFF, 0, GL_NO_ERROR},
    {"lights: [{index: 0, spot_cutoff: 90}]", GL_LIGHT0, GL_SPOT_CUTOFF, 90, GL_NO_ERROR},
    {"lights: [{index: 0, spot_cutoff: 180}]", GL_LIGHT0, GL_SPOT_CUTOFF, 180, GL_NO_ERROR},
    {"lights: [{index: 0, constant_attenuation: -0.1}]", GL_LIGHT0, GL_CONSTANT_ATTENUATION, -0.1f,
     GL_INVALID_VALUE},
    {"lights: [{index: 0, linear_attenuation: -0.1}]", GL_LIGHT0, GL_LINEAR_ATTENUATION, -0.1f,
     GL_INVALID_VALUE},
    {"lights: [{index: 0, quadratic_attenuation: -0.1}]", GL_LIGHT0, GL_QUADRATIC_ATTENUATION,
     -0.1f, GL_INVALID_VALUE},
    {"lights: [{index: 0, constant_attenuation: 0}]", GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0,
     GL_NO_ERROR},
    {"lights: [{index: 7, spot_cutoff: 45}]", GL_LIGHT0 + 7, GL_SPOT_CUTOFF, 45, GL_NO_ERROR},
    {"lights: [{index: 8, spot_cutoff: 45}]", GL_LIGHT0 + 8, GL_SPOT_CUTOFF, 45, GL_INVALID_ENUM},
    {"lights: [{index: -1, spot_cutoff: 45}]", GL_LIGHT0 - 1, GL_SPOT_CUTOFF, 45, GL_INVALID_ENUM},
};

// The GL error name the loader puts in its message, or "" when it loads the case.
std::string loader_verdict(const Probe& probe, const fs::path& dir) {
  const fs::path file = dir / "probe.yaml";
  std::ofstream(file) << probe.yaml_lights
                      << "\nenable: [lighting]\ndraws:\n  - mesh: {grid: {n: 1, size: 2}}\n";
  try {
    load_case(file.string(), "cases", backend_vocabulary());
  } catch (const CaseError& e) {
    for (const char* name : {"GL_INVALID_VALUE", "GL_INVALID_ENUM"})
      if (e.message.find(name) != std::string::npos) return name;
    return "rejected without a GL error name: " + e.message;
  }
  return "";
}

GLenum mesa_verdict(const GlApi& gl, const Probe& probe) {
  while (gl.glGetError() != GL_NO_ERROR) {
  }
  if (probe.pname == GL_SHININESS)
    gl.glMaterialf(probe.light_or_face, probe.pname, probe.value);
  else
    gl.glLightf(probe.light_or_face, probe.pname, probe.value);
  return gl.glGetError();
}

TEST_CASE("Mesa raises the GL error the loader names for every rejected light and material value") {
  const fs::path dir = fs::temp_directory_path() / ("glc-gl-errors-" + std::to_string(getpid()));
  fs::create_directories(dir);
  ContextOrFailure c = create_osmesa_context(GalliumDriver::llvmpipe, 4, 4);
  INFO((c.failure ? c.failure->message : c.context->renderer()));
  REQUIRE(c.context);
  for (const Probe& probe : kProbes) {
    const std::string expected = probe.expected == GL_NO_ERROR ? "" : gl_error_name(probe.expected);
    const GLenum mesa = mesa_verdict(c.context->gl(), probe);
    INFO(probe.yaml_lights << ": spec says " << gl_error_name(probe.expected) << ", Mesa raised "
                           << gl_error_name(mesa));
    CHECK(mesa == probe.expected);
    CHECK(loader_verdict(probe, dir) == expected);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace glc
