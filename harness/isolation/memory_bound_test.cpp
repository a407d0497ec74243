// A worker's memory bound: RLIMIT_AS in an ordinary build, ASan's hard_rss_limit_mb in a build
// with AddressSanitizer (GLC_ADDRESS_SANITIZER), where any RLIMIT_AS starves ASan's shadow
// memory (docs/fuzzing-and-sanitizers.md).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include "harness/isolation/child_process.h"

namespace glc {
namespace {

// RLIMIT_AS as a forked child sees it after limit_own_address_space(mib), so that this test
// process keeps its own limit.
rlim_t address_space_limit_after(long mib) {
  const pid_t pid = fork();
  if (pid == 0) {
    limit_own_address_space(mib);
    rlimit limit{};
    getrlimit(RLIMIT_AS, &limit);
    _exit(limit.rlim_cur == RLIM_INFINITY ? 0 : limit.rlim_cur == rlim_t(mib) << 20 ? 1 : 2);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  REQUIRE(WIFEXITED(status));
  const int code = WEXITSTATUS(status);
  REQUIRE(code != 2);
  return code == 0 ? RLIM_INFINITY : rlim_t(mib) << 20;
}

#ifdef GLC_ADDRESS_SANITIZER

TEST_CASE("under AddressSanitizer the worker's bound is hard_rss_limit_mb, not RLIMIT_AS") {
  CHECK(address_space_limit_after(512) == RLIM_INFINITY);
  std::vector<std::string> env = {"PATH=/usr/bin"};
  add_worker_sanitizer_options(env, 4096);
  CHECK(env == std::vector<std::string>{"PATH=/usr/bin",
                                        "ASAN_OPTIONS=detect_leaks=0:hard_rss_limit_mb=4096"});
  // The parent's own options come after the default, so they may turn leak checks back on,
  // and before the bound, so it wins.
  std::vector<std::string> with_options = {"ASAN_OPTIONS=detect_leaks=1:hard_rss_limit_mb=9"};
  add_worker_sanitizer_options(with_options, 256);
  CHECK(with_options == std::vector<std::string>{"ASAN_OPTIONS=detect_leaks=0:detect_leaks=1:"
                                                 "hard_rss_limit_mb=9:hard_rss_limit_mb=256"});
}

#else

TEST_CASE("the worker's memory bound is its RLIMIT_AS, and its environment stays as it is") {
  CHECK(address_space_limit_after(512) == rlim_t(512) << 20);
  std::vector<std::string> env = {"PATH=/usr/bin", "ASAN_OPTIONS=detect_leaks=0"};
  const std::vector<std::string> before = env;
  add_worker_sanitizer_options(env, 4096);
  CHECK(env == before);
}

#endif

}  // namespace
}  // namespace glc
