// The parent's side of the worker protocol: the child's environment comes from the backend's
// catalog row, an unknown name is refused, and the arguments round-trip through the parser.
#include "harness/isolation/isolated_render.h"

#include <algorithm>

#include <catch2/catch.hpp>

#include "harness/isolation/worker_request.h"

namespace glc {
namespace {

TEST_CASE("Mesa rows render in a child with the driver their row names") {
  const auto has = [](const std::vector<std::string>& env, const std::string& entry) {
    return std::find(env.begin(), env.end(), entry) != env.end();
  };
  CHECK_FALSE(needs_isolation("reference"));
  CHECK(needs_isolation("osmesa"));
  CHECK(has(child_environment("osmesa-softpipe", std::nullopt), "GALLIUM_DRIVER=softpipe"));
  CHECK(has(child_environment("glsl-phong", std::nullopt), "GALLIUM_DRIVER=llvmpipe"));
  CHECK(has(child_environment("egl", std::nullopt), "LIBGL_ALWAYS_SOFTWARE=1"));
  CHECK_FALSE(has(child_environment("egl", 0), "LIBGL_ALWAYS_SOFTWARE=1"));
  // An unknown name is refused, not rendered with some default driver.
  const RenderResult unknown = render_isolated("cases/ambient/default_global.yaml", "osmesa2");
  REQUIRE(unknown.failure);
  CHECK(unknown.failure->message.starts_with("unknown backend 'osmesa2'"));
}

TEST_CASE("the worker accepts exactly the arguments the parent builds") {
  WorkerRequest r;
  r.case_path = "cases/spot/outside.yaml";
  r.backend = "glsl:a.vert,b.frag";
  r.result_dir = "/tmp/x";
  r.repeat = 5;
  r.size = FramebufferSize{512, 256};
  r.address_space_mib = 2048;
  r.egl_device = 1;
  r.softpipe_coverage = true;
  r.smooth_quad_diagonal = QuadDiagonal::v0_v2;
  r.builtin_state = true;
  const WorkerRequest back = parse_worker_arguments(worker_arguments(r));
  CHECK(back.case_path == r.case_path);
  CHECK(back.backend == r.backend);
  CHECK(back.result_dir == r.result_dir);
  CHECK(back.repeat == 5);
  REQUIRE(back.size);
  CHECK(back.size->width == 512);
  CHECK(back.size->height == 256);
  CHECK(back.address_space_mib == 2048);
  CHECK(back.egl_device == 1);
  CHECK(back.softpipe_coverage);
  CHECK(back.smooth_quad_diagonal == QuadDiagonal::v0_v2);
  CHECK(back.builtin_state);
  const WorkerRequest once =
      parse_worker_arguments({"c.yaml", "--backend", "osmesa", "--result", "d"});
  CHECK(once.repeat == 0);
  CHECK_FALSE(once.size);
  CHECK_FALSE(once.softpipe_coverage);
  CHECK_FALSE(once.smooth_quad_diagonal);
  CHECK_FALSE(once.builtin_state);
  CHECK_THROWS_WITH(
      parse_worker_arguments({"c.yaml", "--backend", "osmesa", "--result", "d", "--probe", "x"}),
      "--probe expects builtin-state, got 'x'");
  CHECK(parse_worker_arguments(
            {"c.yaml", "--backend", "reference", "--result", "d", "--quads", "v1-v3"})
            .smooth_quad_diagonal == QuadDiagonal::v1_v3);
  CHECK_THROWS_WITH(parse_worker_arguments(
                        {"c.yaml", "--backend", "reference", "--result", "d", "--quads", "v0-v3"}),
                    "--quads expects v0-v2 or v1-v3, got 'v0-v3'");
  CHECK_THROWS_WITH(parse_worker_arguments({"c.yaml", "--backend", "osmesa"}),
                    "a worker needs CASE, --backend and --result");
  CHECK_THROWS_WITH(parse_size("--size", "512x0"),
                    "--size must be WxH with each side in 1..8192 (e.g. 512x512), got '512x0'");
}

}  // namespace
}  // namespace glc
