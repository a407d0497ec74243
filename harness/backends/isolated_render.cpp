#include "harness/backends/isolated_render.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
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

#include "harness/backends/reference_backend.h"
#include "harness/backends/render_info.h"
#include "harness/image/png_io.h"
#include "harness/image/raw_image.h"

extern char** environ;

namespace glc {
namespace {

namespace fs = std::filesystem;
using Kind = RenderFailure::Kind;

// A private directory for the child's files, removed with everything in it.
class TempDir {
 public:
  TempDir() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/glconform-render-XXXXXX";
    if (mkdtemp(pattern.data()) != nullptr) path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    if (!path_.empty()) fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }  // "" when it could not be made

 private:
  std::string path_;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> child_arguments(const std::string& case_path,
                                         const std::string& backend,
                                         const IsolationOptions& options, const TempDir& dir) {
  std::vector<std::string> args = {options.program.empty() ? default_worker_program()
                                                           : options.program,
                                   "render",
                                   case_path,
                                   "--backend",
                                   backend,
                                   "-o",
                                   dir.path() + "/image.rgba",
                                   "--worker",
                                   "--info",
                                   dir.path() + "/info.txt",
                                   "--address-space-mib",
                                   std::to_string(options.address_space_mib)};
  if (options.egl_device) {
    args.push_back("--egl-device");
    args.push_back(std::to_string(*options.egl_device));
  }
  return args;
}

std::vector<char*> c_strings(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (std::string& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// The child's pid, or -1 with `error` set.
pid_t spawn_child(std::vector<std::string> args, std::vector<std::string> env,
                  const TempDir& dir, std::string& error) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  const std::string out = dir.path() + "/stdout", err = dir.path() + "/stderr";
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

// waitpid with a deadline: the wait status, or nullopt once the child was killed for running
// past it.
std::optional<int> wait_with_deadline(pid_t pid, double timeout_seconds) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration<double>(timeout_seconds);
  auto pause = std::chrono::microseconds(200);
  int status = 0;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid || (done < 0 && errno != EINTR)) return status;
    if (std::chrono::steady_clock::now() >= deadline) break;
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(10000));
  }
  kill(pid, SIGKILL);
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return std::nullopt;
}

std::string seconds_text(double seconds) {
  std::ostringstream s;
  s << seconds;
  return s.str();
}

// The child's stderr after a message of ours, when it said anything.
std::string with_stderr(std::string message, const std::string& child_stderr) {
  return child_stderr.empty() ? message : message + "\n" + child_stderr;
}

RenderResult failure(Kind kind, std::string message) {
  RenderResult r;
  r.failure = RenderFailure{kind, std::move(message)};
  return r;
}

// What the child left: its info file and image for a normal exit, its stderr otherwise.
RenderResult collect(int status, const TempDir& dir) {
  const std::string child_stderr = read_file(dir.path() + "/stderr");
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return failure(Kind::crash, with_stderr("killed by signal " + std::to_string(sig) + " (" +
                                                strsignal(sig) + ")",
                                            child_stderr));
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::optional<RenderResult> info = read_render_info(dir.path() + "/info.txt");
  if (!info)
    return failure(Kind::other, with_stderr("the render exited with code " +
                                                std::to_string(code) + " and left no result",
                                            child_stderr));
  if (code == 0 && !info->failure) {
    try {
      // The worker writes the raw format; a stand-in program may leave a PNG instead.
      const std::string raw = dir.path() + "/image.rgba";
      info->image = fs::exists(raw) ? read_raw_image(raw) : read_png(dir.path() + "/image.png");
    } catch (const std::exception& e) {
      info->failure = RenderFailure{Kind::other, e.what()};
    }
  }
  return *info;
}

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

std::string default_worker_program() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path worker = self.parent_path() / "glconform-worker";
    if (fs::exists(worker, ec)) return worker.string();
  }
  return "/proc/self/exe";
}

bool needs_isolation(const std::string& backend) { return !is_reference_backend(backend); }

std::vector<std::string> child_environment(const std::string& backend,
                                           std::optional<int> egl_device) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    if (starts_with(entry, "GALLIUM_DRIVER=") || starts_with(entry, "LIBGL_ALWAYS_SOFTWARE="))
      continue;
    env.push_back(entry);
  }
  const bool hardware_egl = backend == "egl" && egl_device.has_value();
  if (hardware_egl) return env;  // the device chooses the driver
  env.push_back(backend == "osmesa-softpipe" ? "GALLIUM_DRIVER=softpipe"
                                             : "GALLIUM_DRIVER=llvmpipe");
  if (backend == "egl") env.push_back("LIBGL_ALWAYS_SOFTWARE=1");
  return env;
}

RenderResult render_isolated(const std::string& case_path, const std::string& backend,
                             const IsolationOptions& options) {
  const TempDir dir;
  if (dir.path().empty()) return failure(Kind::other, "cannot make a temporary directory");
  std::string error;
  const pid_t pid = spawn_child(child_arguments(case_path, backend, options, dir),
                                child_environment(backend, options.egl_device), dir, error);
  if (pid < 0) return failure(Kind::other, error);
  const auto start = std::chrono::steady_clock::now();
  const std::optional<int> status = wait_with_deadline(pid, options.timeout_seconds);
  if (!status)
    return failure(Kind::timeout,
                   with_stderr("no result after " + seconds_text(options.timeout_seconds) +
                                   " s; the render was killed",
                               read_file(dir.path() + "/stderr")));
  RenderResult result = collect(*status, dir);
  if (result.seconds == 0)
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace glc
