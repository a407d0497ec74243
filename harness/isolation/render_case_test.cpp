// The reference variant that models a backend: its coverage profile and quad split come from the
// catalog's row and submit path, its label names them, and a worker renders it with them.
#include "harness/isolation/render_case.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "harness/backends/catalog.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

using D = QuadDiagonal;

// One smooth quad whose corners differ in colour, so the two splits give different pictures.
const char* kSmoothQuad = R"(description: One smooth quad with four different corner colours.
size: [32, 32]
draws:
  - primitive: quads
    vertices:
      - {position: [-0.9, -0.9, 0], color: [1, 0, 0, 1]}
      - {position: [0.9, -0.9, 0], color: [0, 1, 0, 1]}
      - {position: [0.9, 0.9, 0], color: [0, 0, 1, 1]}
      - {position: [-0.9, 0.9, 0], color: [1, 1, 1, 1]}
)";

TEST_CASE("the reference modelling a backend takes its driver's quad split on its path") {
  CHECK(modelling_variant("reference", "osmesa") == RenderVariant{"reference"});
  CHECK(modelling_variant("reference", "osmesa@arrays") == RenderVariant{"reference"});
  CHECK(modelling_variant("reference", "egl@arrays") == RenderVariant{"reference"});
  for (const char* v1_v3 : {"osmesa@vbo", "osmesa@display_list", "egl@vbo", "egl@display_list"}) {
    INFO(v1_v3);
    const RenderVariant v = modelling_variant("reference", v1_v3);
    CHECK(v == RenderVariant{"reference", false, D::v1_v3});
    CHECK(v.label() == "reference[quads v1-v3]");
    CHECK(v.coverage_profile().smooth_quad_diagonal == D::v1_v3);
    CHECK(v.coverage_profile().subpixel_bits == CoverageProfile::llvmpipe().subpixel_bits);
  }
  // softpipe splits along v1-v3 on every path, its profile's own split: one variant for all.
  for (const char* softpipe : {"osmesa-softpipe", "osmesa-softpipe@arrays", "osmesa-softpipe@vbo",
                               "osmesa-softpipe@display_list"}) {
    INFO(softpipe);
    const RenderVariant v = modelling_variant("reference", softpipe);
    CHECK(v == RenderVariant{"reference", true});
    CHECK(v.label() == "reference[softpipe]");
    CHECK(v.coverage_profile().smooth_quad_diagonal == D::v1_v3);
    CHECK(v.coverage_profile().fill_rule == CoverageProfile::FillRule::bottom_right);
  }
  // Only a reference takes another driver's rules; the GLSL rows draw with glBegin/glEnd.
  CHECK(modelling_variant("osmesa", "osmesa@vbo") == RenderVariant{"osmesa"});
  CHECK(modelling_variant("osmesa@vbo", "reference") == RenderVariant{"osmesa@vbo"});
  CHECK(modelling_variant("reference-phong", "glsl-phong") == RenderVariant{"reference-phong"});
  CHECK(modelling_variant("reference", "nosuch@vbo") == RenderVariant{"reference"});
  CHECK(RenderVariant{"reference"}.coverage_profile().smooth_quad_diagonal == D::v0_v2);
  CHECK(RenderVariant{"reference", true, D::v0_v2}.label() == "reference[softpipe, quads v0-v2]");
  CHECK(RenderVariant{"reference", true, D::v0_v2}.coverage_profile().smooth_quad_diagonal ==
        D::v0_v2);
}

TEST_CASE("a worker renders the reference with the quad split its variant names") {
  const fs::path dir = fs::temp_directory_path() / ("glc-render-case-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string file = (dir / "quad.yaml").string();
  std::ofstream(file) << kSmoothQuad;
  const LoadedCase loaded = load_case(file, dir.string(), backend_vocabulary());
  for (const RenderVariant& v :
       {RenderVariant{"reference"}, RenderVariant{"reference", false, D::v1_v3},
        RenderVariant{"reference", true}, RenderVariant{"reference", true, D::v0_v2}}) {
    INFO(v.label());
    const RenderResult isolated = render_variant(loaded, v);
    const RenderResult here =
        make_backend(BackendRequest{"reference", v.coverage_profile()})->render(loaded.scene);
    REQUIRE(isolated.image);
    REQUIRE(here.image);
    CHECK(isolated.image->rgba8 == here.image->rgba8);
  }
  // The splits differ on this quad, so the comparisons above tell them apart.
  const RenderResult v0_v2 = render_variant(loaded, RenderVariant{"reference"});
  const RenderResult v1_v3 = render_variant(loaded, RenderVariant{"reference", false, D::v1_v3});
  REQUIRE(v0_v2.image);
  REQUIRE(v1_v3.image);
  CHECK(v0_v2.image->rgba8 != v1_v3.image->rgba8);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace glc
