// The reference's two render paths (reference_impl/render.h RenderPath, docs/fast-reference.md)
// on every case of the suite: the fast path must give the straightforward path's image, edge
// mask, undefined mask and colour buffer bit for bit, in both precisions, both shadings, both
// coverage profiles (llvmpipe's for the Mesa rows, softpipe's for osmesa-softpipe), with each
// deliberate mistake the grader renders, and at a framebuffer size other than the case's, where
// triangles are larger than a block of fragments and rows are longer than the case's.
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "harness/backends/catalog.h"
#include "harness/case/case_files.h"
#include "harness/case/load_case.h"
#include "reference_impl/render.h"

namespace {

std::vector<glc::LoadedCase> suite_cases() {
  std::filesystem::current_path(GLC_SOURCE_DIR);
  std::vector<glc::LoadedCase> cases;
  for (const std::string& path : glc::discover_case_files({"cases"})) try {
      cases.push_back(glc::load_case(path, "cases", glc::backend_vocabulary()));
    } catch (const glc::CaseError& e) {
      FAIL_CHECK(e.what());  // a case the suite cannot load; the others are still compared
    }
  return cases;
}

std::string describe(const glc::RenderOptions& o, const glc::Scene& scene) {
  std::ostringstream s;
  s << (o.precision == glc::Precision::double_precision ? "double" : "float") << ", "
    << (o.shading == glc::Shading::phong ? "phong" : "fixed_function") << ", "
    << (o.coverage.subpixel_bits == 0 ? "softpipe" : "llvmpipe") << " coverage, " << scene.width
    << "x" << scene.height;
  if (o.mistakes.unnormalized_interpolated_normal) s << ", unnormalized_interpolated_normal";
  if (o.mistakes.modelview_normal) s << ", modelview_normal";
  if (o.mistakes.specular_without_diffuse_gate) s << ", specular_without_diffuse_gate";
  if (o.mistakes.no_clamp) s << ", no_clamp";
  return s.str();
}

// The first pixel whose bytes differ, as "(x, y)", or "" when none does.
template <typename T>
std::string first_difference(const std::vector<T>& a, const std::vector<T>& b, int width,
                             std::size_t per_pixel) {
  if (a.size() != b.size())
    return "sizes " + std::to_string(a.size()) + " and " + std::to_string(b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(&a[i], &b[i], sizeof(T)) != 0) {
      const std::size_t pixel = i / per_pixel;
      return "(" + std::to_string(pixel % width) + ", " + std::to_string(pixel / width) + ")";
    }
  return "";
}

// Renders the scene on both paths and counts the checks that could fail.
int check_paths(const glc::LoadedCase& loaded, const glc::Scene& scene, glc::RenderOptions options,
                bool colors) {
  INFO(loaded.path << ": " << describe(options, scene));
  options.path = glc::RenderPath::straightforward;
  const glc::Image expected = glc::render(scene, options);
  options.path = glc::RenderPath::fast;
  const glc::Image fast = glc::render(scene, options);
  CHECK(first_difference(fast.rgba8, expected.rgba8, scene.width, 4) == "");
  CHECK(first_difference(fast.edge_mask, expected.edge_mask, scene.width, 1) == "");
  CHECK(first_difference(fast.undefined_mask, expected.undefined_mask, scene.width, 1) == "");
  if (!colors) return 3;
  options.path = glc::RenderPath::straightforward;
  const std::vector<glm::dvec4> expected_colors = glc::render_colors(scene, options);
  options.path = glc::RenderPath::fast;
  CHECK(first_difference(glc::render_colors(scene, options), expected_colors, scene.width, 1) ==
        "");
  return 4;
}

constexpr glc::Precision kPrecisions[] = {glc::Precision::double_precision,
                                          glc::Precision::single_precision};
constexpr glc::Shading kShadings[] = {glc::Shading::fixed_function, glc::Shading::phong};

}  // namespace

TEST_CASE("the fast path renders every case exactly as the straightforward path does") {
  const std::vector<glc::LoadedCase> cases = suite_cases();
  REQUIRE(cases.size() >= 100);
  int checks = 0;
  for (const glc::LoadedCase& loaded : cases)
    for (const glc::CoverageProfile profile :
         {glc::CoverageProfile::llvmpipe(), glc::CoverageProfile::softpipe()})
      for (const glc::Precision precision : kPrecisions)
        for (const glc::Shading shading : kShadings) {
          glc::RenderOptions options;
          options.precision = precision;
          options.shading = shading;
          options.coverage = profile;
          checks += check_paths(loaded, loaded.scene, options, true);
        }
  CHECK(checks == int(cases.size()) * 2 * 2 * 2 * 4);
}

TEST_CASE("the fast path matches the straightforward path with each deliberate mistake") {
  const std::vector<glc::LoadedCase> cases = suite_cases();
  int checks = 0;
  for (const glc::LoadedCase& loaded : cases)
    for (int mistake = 0; mistake < 4; ++mistake)
      for (const glc::Shading shading : kShadings) {
        glc::RenderOptions options;
        options.shading = shading;
        options.mistakes.unnormalized_interpolated_normal = mistake == 0;
        options.mistakes.modelview_normal = mistake == 1;
        options.mistakes.specular_without_diffuse_gate = mistake == 2;
        options.mistakes.no_clamp = mistake == 3;
        checks += check_paths(loaded, loaded.scene, options, false);
      }
  CHECK(checks == int(cases.size()) * 4 * 2 * 3);
}

TEST_CASE("the fast path matches the straightforward path at a larger, odd framebuffer size") {
  const std::vector<glc::LoadedCase> cases = suite_cases();
  int checks = 0;
  for (const glc::LoadedCase& loaded : cases) {
    glc::Scene scene = loaded.scene;
    scene.width = 203;  // the projection stays: the picture stretches, as a resized window's
    scene.height = 157;
    for (const glc::Precision precision : kPrecisions)
      for (const glc::Shading shading : kShadings) {
        glc::RenderOptions options;
        options.precision = precision;
        options.shading = shading;
        checks += check_paths(loaded, scene, options, false);
      }
  }
  CHECK(checks == int(cases.size()) * 2 * 2 * 3);
}
