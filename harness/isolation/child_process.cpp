#include "harness/isolation/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace glc {
namespace {

namespace fs = std::filesystem;

std::vector<char*> c_strings(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (std::string& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

}  // namespace

// Polls with a growing pause, so short renders are collected within a fraction of a
// millisecond and long ones cost little.
int wait_or_kill(pid_t pid, double timeout_seconds, bool& killed) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_seconds);
  auto pause = std::chrono::microseconds(200);
  int status = 0;
  killed = false;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid || (done < 0 && errno != EINTR)) return status;
    if (std::chrono::steady_clock::now() >= deadline) break;
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(10000));
  }
  kill(pid, SIGKILL);
  killed = true;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

TempDir::TempDir(const std::string& prefix) {
  const char* tmp = std::getenv("TMPDIR");
  // mkdtemp replaces the template's last six characters, which must be 'X'.
  std::string pattern =
      std::string(tmp && *tmp ? tmp : "/tmp") + "/" + prefix + "-" + std::string(6, 'X');
  if (mkdtemp(pattern.data()) != nullptr) path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ignored;
  if (!path_.empty()) fs::remove_all(path_, ignored);
}

ChildOutcome run_child(std::vector<std::string> args, std::vector<std::string> env,
                       const std::string& dir, double timeout_seconds) {
  ChildOutcome outcome;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  const std::string out = dir + "/stdout", err = dir + "/stderr";
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  std::vector<char*> argv = c_strings(args), envp = c_strings(env);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    outcome.start_error = "cannot start " + args[0] + ": " + std::strerror(rc);
    return outcome;
  }
  bool killed = false;
  const int status = wait_or_kill(pid, timeout_seconds, killed);
  if (!killed) outcome.wait_status = status;
  outcome.stderr_text = read_text_file(err);
  return outcome;
}

std::string signal_text(int wait_status) {
  const int sig = WTERMSIG(wait_status);
  return "killed by signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void limit_own_address_space(long mib) {
#ifdef GLC_ADDRESS_SANITIZER
  static_cast<void>(mib);
#else
  const rlim_t bytes = static_cast<rlim_t>(mib) * 1024 * 1024;
  const rlimit limit{bytes, bytes};
  setrlimit(RLIMIT_AS, &limit);
#endif
}

void add_worker_sanitizer_options(std::vector<std::string>& env, long mib) {
#ifdef GLC_ADDRESS_SANITIZER
  const std::string key = "ASAN_OPTIONS=";
  const auto held = std::find_if(
      env.begin(), env.end(), [&](const std::string& entry) { return entry.rfind(key, 0) == 0; });
  std::string options = "detect_leaks=0";
  if (held != env.end()) {
    if (held->size() > key.size()) options += ":" + held->substr(key.size());
    env.erase(held);
  }
  env.push_back(key + options + ":hard_rss_limit_mb=" + std::to_string(mib));
#else
  static_cast<void>(env);
  static_cast<void>(mib);
#endif
}

bool die_with_parent() {
  const pid_t parent = getppid();
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  return getppid() == parent;  // the parent may have died before prctl took effect
}

}  // namespace glc
