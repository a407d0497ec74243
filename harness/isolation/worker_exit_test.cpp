// How the parent reads a worker that said one thing and exited with another: a worker that
// wrote a successful info.txt and then exited nonzero, as one does when a sanitizer reports at
// exit (LeakSanitizer), has failed.
#include <sys/stat.h>

#include <fstream>
#include <string>

#include <catch2/catch.hpp>

#include "harness/isolation/child_process.h"
#include "harness/isolation/isolated_render.h"

namespace glc {
namespace {

// A stand-in worker: writes a successful info.txt and an image into --result DIR, says
// something on stderr and exits 23, LeakSanitizer's exit code.
constexpr const char* kSuccessThenExit23 = R"(#!/bin/sh
while [ $# -gt 0 ]; do
  if [ "$1" = --result ]; then dir=$2; fi
  shift
done
printf 'status ok\nrenderer stand-in\nversion 1\nseconds 0.001\nmessage\n' > "$dir/info.txt"
printf 'GLCRGBA8 1 1\n\377\377\377\377' > "$dir/image.rgba"
echo 'ERROR: LeakSanitizer: detected memory leaks' >&2
exit 23
)";

TEST_CASE("a worker that reports success and then exits nonzero has failed") {
  const TempDir dir("glc-worker-exit-test");
  REQUIRE_FALSE(dir.path().empty());
  const std::string program = dir.path() + "/worker.sh";
  std::ofstream(program) << kSuccessThenExit23;
  chmod(program.c_str(), 0700);
  IsolationOptions options;
  options.program = program;
  const RenderResult result =
      render_isolated("cases/ambient/default_global.yaml", "osmesa", options);
  REQUIRE(result.failure);
  CHECK(result.failure->kind == RenderFailure::Kind::other);
  CHECK(result.failure->message.find("reported success, then exited with code 23") !=
        std::string::npos);
  CHECK(result.failure->message.find("LeakSanitizer") != std::string::npos);
  CHECK_FALSE(result.image);
}

}  // namespace
}  // namespace glc
