#include "harness/cli/bench_child.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "harness/backends/isolated_render.h"
#include "harness/backends/render_info.h"
#include "harness/case/load_case.h"
#include "harness/image/raw_image.h"

namespace glc {
namespace {

namespace fs = std::filesystem;
using Kind = RenderFailure::Kind;

constexpr double kSecondsPerRender = 30;  // the suite's per-render timeout (isolated_render.h)
constexpr long kAddressSpaceMib = 4096;   // and its child's RLIMIT_AS

class TempDir {
 public:
  TempDir() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/glconform-bench-XXXXXX";
    if (mkdtemp(pattern.data()) != nullptr) path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    if (!path_.empty()) fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TimedRender failed(Kind kind, std::string message) {
  TimedRender t;
  t.failure = RenderFailure{kind, std::move(message)};
  return t;
}

std::string self_program() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? "/proc/self/exe" : self.string();
}

std::vector<std::string> child_arguments(const std::string& case_path, const std::string& backend,
                                         int repeat, const std::optional<FramebufferSize>& size,
                                         const std::string& dir) {
  std::vector<std::string> args = {self_program(), "bench", "--worker", case_path,
                                   "--backend",    backend, "--repeat", std::to_string(repeat),
                                   "--result",     dir};
  if (size) {
    args.push_back("--size");
    args.push_back(std::to_string(size->width) + "x" + std::to_string(size->height));
  }
  return args;
}

std::vector<char*> c_strings(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (std::string& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// The child's pid, or -1 with `error` set. Its stdout and stderr go to files in `dir`.
pid_t spawn_child(std::vector<std::string> args, std::vector<std::string> env,
                  const std::string& dir, std::string& error) {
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
  if (rc == 0) return pid;
  error = "cannot start " + args[0] + ": " + std::strerror(rc);
  return -1;
}

// The wait status, or nullopt once the child was killed for running past the deadline.
std::optional<int> wait_with_deadline(pid_t pid, double timeout_seconds) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_seconds);
  int status = 0;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid || (done < 0 && errno != EINTR)) return status;
    if (std::chrono::steady_clock::now() >= deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGKILL);
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return std::nullopt;
}

std::vector<double> read_times(const std::string& path) {
  std::ifstream in(path);
  std::vector<double> seconds;
  for (double s = 0; in >> s;) seconds.push_back(s);
  return seconds;
}

TimedRender collect(int status, const std::string& dir, int repeat) {
  const std::string child_stderr = read_text(dir + "/stderr");
  if (WIFSIGNALED(status))
    return failed(Kind::crash, "killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
                                   strsignal(WTERMSIG(status)) + ")\n" + child_stderr);
  const std::optional<RenderResult> info = read_render_info(dir + "/info.txt");
  if (!info) return failed(Kind::other, "the timing child left no result\n" + child_stderr);
  if (info->failure) return failed(info->failure->kind, info->failure->message);
  TimedRender t;
  t.renderer = info->renderer;
  t.seconds = read_times(dir + "/times.txt");
  if (static_cast<int>(t.seconds.size()) != repeat)
    return failed(Kind::other, "the timing child reported " + std::to_string(t.seconds.size()) +
                                   " times, expected " + std::to_string(repeat));
  try {
    t.image = read_raw_image(dir + "/image.rgba");
  } catch (const std::exception& e) {
    return failed(Kind::other, e.what());
  }
  return t;
}

void limit_address_space(long mib) {
  const rlim_t bytes = static_cast<rlim_t>(mib) * 1024 * 1024;
  const rlimit limit{bytes, bytes};
  setrlimit(RLIMIT_AS, &limit);
}

void write_times(const std::string& path, const std::vector<double>& seconds) {
  std::ofstream out(path);
  out.precision(9);
  for (const double s : seconds) out << s << "\n";
  if (!out) throw std::runtime_error(path + ": cannot write the times");
}

}  // namespace

TimedRender time_in_child(const std::string& case_path, const std::string& backend, int repeat,
                          const std::optional<FramebufferSize>& size) {
  const TempDir dir;
  if (dir.path().empty()) return failed(Kind::other, "cannot make a temporary directory");
  std::string error;
  const pid_t pid = spawn_child(child_arguments(case_path, backend, repeat, size, dir.path()),
                                child_environment(backend, std::nullopt), dir.path(), error);
  if (pid < 0) return failed(Kind::other, error);
  const double timeout = kSecondsPerRender * (repeat + 1);
  const std::optional<int> status = wait_with_deadline(pid, timeout);
  if (!status)
    return failed(Kind::timeout,
                  "no result after " + std::to_string(timeout) + " s; the timing child was killed");
  return collect(*status, dir.path(), repeat);
}

int bench_worker(const Args& args) {
  BenchWorkerArgs w;
  LoadedCase loaded;
  try {
    w = parse_bench_worker_args(args);
    loaded = load_case(w.case_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glconform bench --worker: %s\n", e.what());
    return 2;
  }
  std::unique_ptr<Backend> backend = make_backend(w.backend);
  if (!backend) {
    std::fprintf(stderr, "glconform bench --worker: unknown backend '%s'\n", w.backend.c_str());
    return 2;
  }
  apply_size(loaded.scene, w.size);
  try {
    limit_address_space(kAddressSpaceMib);
    const TimedRender t = time_renders(*backend, loaded.scene, w.repeat);
    RenderResult info;
    info.failure = t.failure;
    info.renderer = t.renderer;
    if (!t.failure) {
      write_times(w.result_dir + "/times.txt", t.seconds);
      write_raw_image(w.result_dir + "/image.rgba", *t.image);
    }
    write_render_info(w.result_dir + "/info.txt", info);
    return t.failure ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glconform bench --worker: %s\n", e.what());
    return 1;
  }
}

}  // namespace glc
