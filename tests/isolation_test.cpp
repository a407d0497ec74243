// Renders in child processes through the real glconform binary: every Mesa backend on a small
// lit sphere case, and a crashing and an endless render that must become `crash` and `timeout`
// results without disturbing the renders around them (isolated_render.h).
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include <catch2/catch.hpp>

#include "harness/backends/catalog.h"
#include "harness/case/load_case.h"
#include "harness/isolation/isolated_render.h"

namespace glc {
namespace {

namespace fs = std::filesystem;
using Kind = RenderFailure::Kind;

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("glc-isolation-" + std::to_string(getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
};

const char* kLitSphere = R"(# Every lighting feature on a small sphere: attenuation, spot, local
# viewer, two-sided, separate specular.
description: A small lit sphere for the isolation tests.
size: [32, 32]
light_model: {local_viewer: true, two_side: true, color_control: separate_specular_color}
lights:
  - {index: 0, position: [1, 1, 2, 1], quadratic_attenuation: 0.05}
  - {index: 1, diffuse: [0.3, 0.2, 0.6, 1], position: [-1, 0, 1, 0]}
  - {index: 2, diffuse: [0.5, 0.5, 0.5, 1], position: [0, 2, 2, 1], spot_direction: [0, -1, -1],
     spot_cutoff: 30, spot_exponent: 4}
material: {specular: [0.5, 0.5, 0.5, 1], shininess: 20}
enable: [lighting, depth_test, normalize]
draws:
  - mesh: {sphere: {radius: 0.9, slices: 16, stacks: 8}}
)";

const char* kPlainVertex =
    "#version 120\nvoid main() { gl_Position = ftransform(); gl_FrontColor = gl_Color; }\n";

// An endless loop: x never drops below the unset uniform (0). llvmpipe ends any loop after
// 65535 iterations (measured: a bare endless loop returns in under a second), so each
// iteration does 256 dependent sin() steps to keep the capped loop running for minutes.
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

IsolationOptions options(double timeout_seconds = 60) {
  IsolationOptions o;
  o.program = GLC_PROGRAM;
  o.timeout_seconds = timeout_seconds;
  return o;
}

std::string describe(const RenderResult& r) {
  return r.failure ? std::string(r.failure->message) : "rendered by " + r.renderer;
}

int max_difference(const Image& a, const Image& b) {
  int m = 0;
  for (std::size_t i = 0; i < a.rgba8.size(); ++i)
    m = std::max(m, std::abs(a.rgba8[i] - b.rgba8[i]));
  return m;
}

TEST_CASE("every Mesa backend renders the lit sphere in a child and reports its renderer") {
  const Scratch scratch;
  const std::string sphere = scratch.write("sphere.yaml", kLitSphere);
  struct Expected {
    const char* backend;
    const char* renderer_prefix;
  };
  const Expected expected[] = {{"osmesa", "llvmpipe"},
                               {"osmesa-softpipe", "softpipe"},
                               {"egl", "llvmpipe"},
                               {"glsl-gouraud", "llvmpipe"},
                               {"glsl-phong", "llvmpipe"}};
  std::map<std::string, Image> images;
  for (const Expected& e : expected) {
    const RenderResult r = render_isolated(sphere, e.backend, options());
    INFO(e.backend << ": " << describe(r));
    REQUIRE(r.image.has_value());
    CHECK(r.image->width == 32);
    CHECK(r.renderer.rfind(e.renderer_prefix, 0) == 0);
    CHECK(r.version.find("Mesa") != std::string::npos);
    CHECK(r.seconds > 0);
    images[e.backend] = *r.image;
  }
  CHECK(max_difference(images["osmesa"], images["egl"]) == 0);  // docs/mesa-notes.md
  CHECK(max_difference(images["osmesa"], images["glsl-gouraud"]) <= 1);
  CHECK(max_difference(images["osmesa"], images["osmesa-softpipe"]) <= 1);
  // Per-fragment lighting differs from per-vertex by design, but is the same lit sphere.
  const int phong = max_difference(images["glsl-gouraud"], images["glsl-phong"]);
  INFO("glsl-phong vs glsl-gouraud: max " << phong << " LSB");
  CHECK(phong > 0);
  CHECK(phong < 64);
}

TEST_CASE("a crashing and an endless render become crash and timeout and leave the others intact") {
  const Scratch scratch;
  const std::string sphere = scratch.write("sphere.yaml", kLitSphere);
  // A stand-in for a driver that dies mid-render: says something on stderr, then SIGSEGV.
  const std::string crasher =
      scratch.write("crash.sh", "#!/bin/sh\necho 'llvmpipe: about to crash' >&2\nkill -SEGV $$\n");
  chmod(crasher.c_str(), 0755);
  const std::string vert = scratch.write("plain.vert", kPlainVertex);
  const std::string endless = scratch.write("endless.frag", kEndlessFragment);

  const RenderResult before = render_isolated(sphere, "osmesa", options());
  REQUIRE(before.image.has_value());

  IsolationOptions crash_options = options();
  crash_options.program = crasher;
  const RenderResult crash = render_isolated(sphere, "osmesa", crash_options);
  INFO(describe(crash));
  REQUIRE(crash.failure.has_value());
  CHECK(crash.failure->kind == Kind::crash);
  CHECK(crash.failure->message.rfind("killed by signal 11", 0) == 0);
  CHECK(crash.failure->message.find("llvmpipe: about to crash") != std::string::npos);

  const double limit = 2;
  const auto start = std::chrono::steady_clock::now();
  const RenderResult timeout =
      render_isolated(sphere, "glsl:" + vert + "," + endless, options(limit));
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  INFO(describe(timeout) << " after " << waited << " s");
  REQUIRE(timeout.failure.has_value());
  CHECK(timeout.failure->kind == Kind::timeout);
  CHECK(waited >= limit);
  CHECK(waited < limit + 3);

  const RenderResult after = render_isolated(sphere, "osmesa", options());
  REQUIRE(after.image.has_value());
  CHECK(after.image->rgba8 == before.image->rgba8);
}

TEST_CASE("a render worker on an endless shader dies with its parent") {
  const Scratch scratch;
  const std::string sphere = scratch.write("sphere.yaml", kLitSphere);
  const std::string vert = scratch.write("plain.vert", kPlainVertex);
  const std::string endless = scratch.write("endless.frag", kEndlessFragment);
  const std::string pid_file = (scratch.dir / "worker.pid").string();
  // A parent shell starts the worker in the background, records its pid and then is killed
  // (SIGKILL): nothing of its own can clean up, so only the kernel's parent-death signal can.
  const std::string command = "sh -c '" + std::string(GLC_PROGRAM) + " worker " + sphere +
                              " --backend glsl:" + vert + "," + endless + " --result " +
                              scratch.dir.string() + " & echo $! > " + pid_file +
                              "; sleep 1; kill -KILL $$'";
  REQUIRE(std::system(command.c_str()) != -1);
  long worker = 0;
  std::ifstream(pid_file) >> worker;
  REQUIRE(worker > 0);
  bool gone = false;
  for (int i = 0; i < 50 && !gone; ++i) {
    gone = kill(static_cast<pid_t>(worker), 0) != 0;  // reaped by init once killed
    if (!gone) usleep(100 * 1000);
  }
  if (!gone) kill(static_cast<pid_t>(worker), SIGKILL);  // leave no runaway behind either way
  CHECK(gone);
}

TEST_CASE("the child's own failures come back as results with their messages") {
  const Scratch scratch;
  const std::string sphere = scratch.write("sphere.yaml", kLitSphere);
  const std::string vert = scratch.write("plain.vert", kPlainVertex);
  const std::string broken =
      scratch.write("broken.frag", "#version 120\nvoid main() { gl_FragColor = oops; }\n");
  const RenderResult compile = render_isolated(sphere, "glsl:" + vert + "," + broken, options());
  INFO(describe(compile));
  REQUIRE(compile.failure.has_value());
  CHECK(compile.failure->kind == Kind::compile_error);
  CHECK(compile.failure->message.find("broken.frag: compile failed") != std::string::npos);
  CHECK(compile.renderer.rfind("llvmpipe", 0) == 0);

  // The memory bound reaches the child: 256 MiB is too little even to map libOSMesa (LLVM
  // inside). Under AddressSanitizer the bound is ASan's hard_rss_limit_mb instead of RLIMIT_AS
  // (child_process.h), and ASan's own report names it.
  IsolationOptions small = options();
  small.address_space_mib = 256;
  const RenderResult starved = render_isolated(sphere, "osmesa", small);
  INFO(describe(starved));
  REQUIRE(starved.failure.has_value());
#ifdef GLC_ADDRESS_SANITIZER
  CHECK(starved.failure->message.find("hard rss limit exhausted (256Mb") != std::string::npos);
#else
  CHECK(starved.failure->message.find("failed to map segment") != std::string::npos);
#endif

  const std::string bad = scratch.write("bad.yaml", "lights:\n  - index: 9\ndraws: []\n");
  const RenderResult rejected = render_isolated(bad, "osmesa", options());
  INFO(describe(rejected));
  REQUIRE(rejected.failure.has_value());
  CHECK(rejected.failure->kind == Kind::other);
  CHECK(rejected.failure->message.find("bad.yaml:2:") != std::string::npos);
}

TEST_CASE("the child's environment names the Gallium driver its backend needs") {
  auto has = [](const std::vector<std::string>& env, const std::string& entry) {
    return std::count(env.begin(), env.end(), entry);
  };
  setenv("GALLIUM_DRIVER", "swr", 1);
  const auto softpipe = child_environment("osmesa-softpipe", std::nullopt);
  CHECK(has(softpipe, "GALLIUM_DRIVER=softpipe") == 1);
  CHECK(has(softpipe, "GALLIUM_DRIVER=swr") == 0);
  CHECK(has(child_environment("glsl-phong", std::nullopt), "GALLIUM_DRIVER=llvmpipe") == 1);
  const auto egl = child_environment("egl", std::nullopt);
  CHECK(has(egl, "LIBGL_ALWAYS_SOFTWARE=1") == 1);
  const auto device = child_environment("egl", 1);
  CHECK(has(device, "LIBGL_ALWAYS_SOFTWARE=1") == 0);
  CHECK(has(device, "GALLIUM_DRIVER=llvmpipe") == 0);
  unsetenv("GALLIUM_DRIVER");
}

// The reference renders in a worker too (render_case.h), under the bounds a Mesa render has:
// a case within the loader's work limits can still ask for more memory or time than a render
// is given, and that must become a result, not the end of the parent.
TEST_CASE("the reference renders in a worker, bounded like Mesa: out of memory and timeout") {
  const Scratch scratch;
  // 8192 x 8192 pixels: the reference's double colour and depth buffers take 2.5 GiB.
  const std::string huge = scratch.write("huge.yaml", R"(size: [8192, 8192]
draws:
  - vertices: [{position: [-1, -1, 0]}, {position: [1, -1, 0]}, {position: [0, 1, 0]}]
)");
  IsolationOptions small = options();
  small.address_space_mib = 1024;
  const RenderResult out_of_memory = render_isolated(huge, "reference", small);
  INFO(describe(out_of_memory));
  REQUIRE(out_of_memory.failure);
  CHECK(out_of_memory.failure->kind != Kind::not_supported);
  CHECK(out_of_memory.failure->kind != Kind::timeout);
  // 130,050 lit triangles over 4 megapixels take the reference seconds, not 50 ms.
  const std::string slow = scratch.write("slow.yaml", R"(size: [2048, 2048]
enable: [lighting]
lights: [{index: 0}]
draws:
  - mesh: {grid: {n: 255, size: 2}}
)");
  const RenderResult timed_out = render_isolated(slow, "reference", options(0.05));
  INFO(describe(timed_out));
  REQUIRE(timed_out.failure);
  CHECK(timed_out.failure->kind == Kind::timeout);
}

TEST_CASE("a reference in a worker keeps its coverage profile") {
  const Scratch scratch;
  const std::string sphere = scratch.write("sphere.yaml", kLitSphere);
  for (const bool softpipe : {false, true}) {
    WorkerRequest request;
    request.case_path = sphere;
    request.backend = "reference";
    request.softpipe_coverage = softpipe;
    const RenderResult child = render_isolated(request, options());
    INFO(describe(child));
    REQUIRE_FALSE(child.failure);
    const LoadedCase loaded = load_case(sphere, "cases", backend_vocabulary());
    const RenderResult here =
        make_backend(BackendRequest{"reference", softpipe ? CoverageProfile::softpipe()
                                                          : CoverageProfile::llvmpipe()})
            ->render(loaded.scene);
    REQUIRE_FALSE(here.failure);
    CHECK(child.image->rgba8 == here.image->rgba8);
  }
}

}  // namespace
}  // namespace glc
