// The persistent workers (worker_pool.h): a render in a worker that has rendered something else
// gives the bytes a fresh worker gives; a crash or a hang costs only its render and the next one
// starts a fresh worker; the memory bound holds per worker; a hanging render on a seated thread
// gives up its slot before its deadline, and still ends as a timeout at the deadline.
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <catch2/catch.hpp>

#include "harness/isolation/isolated_render.h"
#include "harness/isolation/job_slots.h"
#include "harness/isolation/worker_pool.h"
#include "harness/isolation/worker_request.h"

namespace glc {
namespace {

namespace fs = std::filesystem;
using Kind = RenderFailure::Kind;

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("glc-worker-pool-" + std::to_string(getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
};

// Case A sets everything it can away from GL's defaults; case B leaves everything at them, so
// any state A left behind would show in B.
const char* kBusyCase = R"(description: Every state away from its default.
size: [40, 24]
clear: [0.3, 0.1, 0.2, 1]
light_model: {ambient: [0.5, 0.1, 0.1, 1], local_viewer: true, two_side: true,
              color_control: separate_specular_color}
lights:
  - {index: 0, position: [1, 1, 2, 1], quadratic_attenuation: 0.05}
  - {index: 3, diffuse: [0.3, 0.9, 0.6, 1], position: [-1, 0, 1, 0]}
  - {index: 7, diffuse: [0.5, 0.5, 0.5, 1], position: [0, 2, 2, 1], spot_direction: [0, -1, -1],
     spot_cutoff: 30, spot_exponent: 4}
material: {emission: [0.2, 0, 0, 1], specular: [0.5, 0.5, 0.5, 1], shininess: 20}
enable: [lighting, depth_test, normalize, color_material]
color_material: {mode: specular}
draws:
  - mesh: {sphere: {radius: 0.7, slices: 12, stacks: 6}}
)";

const char* kPlainCase = R"(description: A lit sphere with the GL's defaults.
size: [32, 32]
lights:
  - {index: 0}
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 0.9, slices: 16, stacks: 8}}
)";

const char* kVertex = R"(#version 120
varying vec3 n;
void main() { n = gl_NormalMatrix * gl_Normal; gl_Position = ftransform(); }
)";
const char* kFragment = R"(#version 120
varying vec3 n;
void main() {
  float d = max(dot(normalize(n), normalize(gl_LightSource[0].position.xyz)), 0.0);
  gl_FragColor = gl_LightModel.ambient + d * gl_LightSource[0].diffuse;
}
)";

// Never ends in time: see tests/isolation_test.cpp's kEndlessFragment.
const char* kEndlessFragment = R"(#version 120
uniform float never_reached;
#define STEP x = abs(x * 1.0001 + sin(x));
#define STEP8 STEP STEP STEP STEP STEP STEP STEP STEP
#define STEP64 STEP8 STEP8 STEP8 STEP8 STEP8 STEP8 STEP8 STEP8
void main() {
  float x = gl_FragCoord.x + 1.0;
  while (x >= never_reached) {
    STEP64 STEP64 STEP64 STEP64
  }
  gl_FragColor = vec4(x);
}
)";
const char* kPlainVertex =
    "#version 120\nvoid main() { gl_Position = ftransform(); gl_FrontColor = gl_Color; }\n";

IsolationOptions pooled(double timeout_seconds = 60) {
  IsolationOptions o;
  o.timeout_seconds = timeout_seconds;
  o.persistent = true;
  return o;
}

IsolationOptions fresh() {
  IsolationOptions o = pooled();
  o.persistent = false;
  return o;
}

std::string describe(const RenderResult& r) {
  return r.failure ? r.failure->message : "rendered by " + r.renderer;
}

TEST_CASE("a request line carries every argument, tabs and backslashes included") {
  WorkerRequest r;
  r.case_path = "/tmp/a\tb\\c\nd.yaml";
  r.backend = "glsl:x y.vert,z.frag";
  r.result_dir = "/tmp/r";
  r.size = FramebufferSize{64, 32};
  r.softpipe_coverage = true;
  r.smooth_quad_diagonal = QuadDiagonal::v1_v3;
  const std::string line = request_line(r);
  CHECK(line.find('\n') == std::string::npos);
  const WorkerRequest back = parse_request_line(line);
  CHECK(back.case_path == r.case_path);
  CHECK(back.backend == r.backend);
  CHECK(back.result_dir == r.result_dir);
  CHECK(back.size->width == 64);
  CHECK(back.softpipe_coverage);
  CHECK(back.smooth_quad_diagonal == QuadDiagonal::v1_v3);
  CHECK_THROWS_AS(parse_request_line("a\\x"), std::invalid_argument);
  CHECK(parse_answer_line("done 3") == 3);
  CHECK_FALSE(parse_answer_line("dome 3"));
  CHECK(*parse_serve_arguments(serve_arguments(2048)) == 2048);
}

TEST_CASE("a worker that rendered another case renders a case as a fresh worker does") {
  const Scratch scratch;
  const std::string busy = scratch.write("busy.yaml", kBusyCase);
  const std::string plain = scratch.write("plain.yaml", kPlainCase);
  const std::string user =
      "glsl:" + scratch.write("user.vert", kVertex) + "," + scratch.write("user.frag", kFragment);
  for (const std::string backend :
       {"osmesa", "osmesa-softpipe", "egl", "glsl-gouraud", "glsl-phong", user.c_str()}) {
    INFO(backend);
    WorkerPool::instance().clear();
    const int started = WorkerPool::instance().started();
    const RenderResult first = render_isolated(busy, backend, pooled());
    const RenderResult second = render_isolated(plain, backend, pooled());
    const RenderResult again = render_isolated(busy, backend, pooled());
    INFO(describe(first) << "; " << describe(second) << "; " << describe(again));
    CHECK(WorkerPool::instance().started() == started + 1);  // one worker did all three
    const RenderResult alone = render_isolated(plain, backend, fresh());
    const RenderResult busy_alone = render_isolated(busy, backend, fresh());
    REQUIRE(second.image);
    REQUIRE(alone.image);
    REQUIRE(again.image);
    REQUIRE(busy_alone.image);
    CHECK(second.image->width == 32);
    CHECK(second.image->rgba8 == alone.image->rgba8);
    CHECK(again.image->rgba8 == busy_alone.image->rgba8);
    CHECK(second.renderer == alone.renderer);
  }
}

TEST_CASE("a hang or a crash costs its render only, and the next render gets a fresh worker") {
  const Scratch scratch;
  const std::string plain = scratch.write("plain.yaml", kPlainCase);
  const std::string endless = "glsl:" + scratch.write("plain.vert", kPlainVertex) + "," +
                              scratch.write("endless.frag", kEndlessFragment);
  WorkerPool::instance().clear();
  const RenderResult before = render_isolated(plain, "osmesa", pooled());
  REQUIRE(before.image);
  const int started = WorkerPool::instance().started();
  const RenderResult hang = render_isolated(plain, endless, pooled(2));
  INFO(describe(hang));
  REQUIRE(hang.failure);
  CHECK(hang.failure->kind == Kind::timeout);
  CHECK(hang.failure->message.rfind("no result after 2 s; the render was killed", 0) == 0);
  CHECK(WorkerPool::instance().started() == started);  // the llvmpipe worker took the hang
  const RenderResult after = render_isolated(plain, "osmesa", pooled());
  REQUIRE(after.image);
  CHECK(after.image->rgba8 == before.image->rgba8);
  CHECK(WorkerPool::instance().started() == started + 1);  // restarted

  // A stand-in for a worker whose driver dies mid-render.
  const std::string crasher =
      scratch.write("crash.sh", "#!/bin/sh\necho 'llvmpipe: about to crash' >&2\nkill -SEGV $$\n");
  chmod(crasher.c_str(), 0755);
  IsolationOptions crash_options = pooled();
  crash_options.program = crasher;
  const RenderResult crash = render_isolated(plain, "osmesa", crash_options);
  INFO(describe(crash));
  REQUIRE(crash.failure);
  CHECK(crash.failure->kind == Kind::crash);
  CHECK(crash.failure->message.rfind("killed by signal 11", 0) == 0);
  CHECK(crash.failure->message.find("llvmpipe: about to crash") != std::string::npos);
  const RenderResult last = render_isolated(plain, "osmesa", pooled());
  REQUIRE(last.image);
  CHECK(last.image->rgba8 == before.image->rgba8);
}

TEST_CASE("the memory bound holds in a persistent worker") {
  const Scratch scratch;
  const std::string plain = scratch.write("plain.yaml", kPlainCase);
  IsolationOptions small = pooled();
  small.address_space_mib = 128;  // glconform-worker itself fits in 256
  const RenderResult starved = render_isolated(plain, "osmesa", small);
  INFO(describe(starved));
  REQUIRE(starved.failure);
#ifdef GLC_ADDRESS_SANITIZER
  CHECK(starved.failure->message.find("hard rss limit exhausted (128Mb") != std::string::npos);
#else
  CHECK(starved.failure->message.find("failed to map segment") != std::string::npos);
#endif
  // The bound is part of the worker's identity: an ordinary render is not given that worker.
  const RenderResult ordinary = render_isolated(plain, "osmesa", pooled());
  INFO(describe(ordinary));
  CHECK(ordinary.image);
}

TEST_CASE("a hanging render gives up its job slot before its deadline, then times out at it") {
  const Scratch scratch;
  const std::string plain = scratch.write("plain.yaml", kPlainCase);
  const std::string endless = "glsl:" + scratch.write("plain.vert", kPlainVertex) + "," +
                              scratch.write("endless.frag", kEndlessFragment);
  JobSlots slots(1);
  std::atomic<bool> seated{false}, hang_done{false};
  RenderResult hang;
  double hang_seconds = 0;
  const double limit = 4 * kBackgroundGraceSeconds;
  std::thread hanging([&] {
    const JobSlots::Seat seat(slots);
    seated = true;
    const auto start = std::chrono::steady_clock::now();
    hang = render_isolated(plain, endless, pooled(limit));
    hang_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    hang_done = true;
  });
  // Once the hanging thread holds the only slot, ask for it: it comes free when that render
  // steps aside, while the render is still running.
  while (!seated) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  bool freed_while_hanging = false;
  {
    const JobSlots::Seat seat(slots);
    freed_while_hanging = !hang_done;
    const RenderResult meanwhile = render_isolated(plain, "osmesa", pooled());
    CHECK(meanwhile.image);
  }
  hanging.join();
  CHECK(freed_while_hanging);
  INFO(describe(hang));
  REQUIRE(hang.failure);
  CHECK(hang.failure->kind == Kind::timeout);
  CHECK(hang_seconds >= limit);  // the deadline is the user's, whole
}

}  // namespace
}  // namespace glc
