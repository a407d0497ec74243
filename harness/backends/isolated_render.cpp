#include "harness/backends/isolated_render.h"

#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <sstream>

#include "harness/backends/catalog.h"
#include "harness/backends/child_process.h"
#include "harness/backends/render_info.h"
#include "harness/image/png_io.h"
#include "harness/image/raw_image.h"

extern char** environ;

namespace glc {
namespace {

namespace fs = std::filesystem;
using Kind = RenderFailure::Kind;

std::vector<std::string> child_arguments(const std::string& case_path, const std::string& backend,
                                         const IsolationOptions& options, const TempDir& dir) {
  std::vector<std::string> args = {
      options.program.empty() ? default_worker_program() : options.program,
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
RenderResult collect(int status, const TempDir& dir, const std::string& child_stderr) {
  if (WIFSIGNALED(status))
    return failure(Kind::crash, with_stderr(signal_text(status), child_stderr));
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::optional<RenderResult> info = read_render_info(dir.path() + "/info.txt");
  if (!info)
    return failure(Kind::other, with_stderr("the render exited with code " + std::to_string(code) +
                                                " and left no result",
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

bool starts_with(const std::string& s, const char* prefix) {
  return s.rfind(prefix, 0) == 0;
}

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

bool needs_isolation(const std::string& backend) {
  const CatalogRow* row = find_backend(backend);
  return row == nullptr || row->isolated;  // render_isolated refuses an unknown name
}

std::vector<std::string> child_environment(const std::string& backend,
                                           std::optional<int> egl_device) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    if (starts_with(entry, "GALLIUM_DRIVER=") || starts_with(entry, "LIBGL_ALWAYS_SOFTWARE="))
      continue;
    env.push_back(entry);
  }
  const CatalogRow* row = find_backend(backend);
  if (row == nullptr || row->gallium_driver.empty()) return env;
  if (row->takes_egl_device && egl_device.has_value()) return env;  // the device chooses
  env.push_back("GALLIUM_DRIVER=" + std::string(row->gallium_driver));
  if (row->software_egl) env.push_back("LIBGL_ALWAYS_SOFTWARE=1");
  return env;
}

RenderResult render_isolated(const std::string& case_path, const std::string& backend,
                             const IsolationOptions& options) {
  if (find_backend(backend) == nullptr)
    return failure(Kind::other,
                   "unknown backend '" + backend + "' (known: " + known_backend_list() + ")");
  const TempDir dir("glconform-render");
  if (dir.path().empty()) return failure(Kind::other, "cannot make a temporary directory");
  const auto start = std::chrono::steady_clock::now();
  const ChildOutcome child = run_child(child_arguments(case_path, backend, options, dir),
                                       child_environment(backend, options.egl_device), dir.path(),
                                       options.timeout_seconds);
  if (!child.start_error.empty()) return failure(Kind::other, child.start_error);
  if (!child.wait_status)
    return failure(Kind::timeout,
                   with_stderr("no result after " + seconds_text(options.timeout_seconds) +
                                   " s; the render was killed",
                               child.stderr_text));
  RenderResult result = collect(*child.wait_status, dir, child.stderr_text);
  if (result.seconds == 0)
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace glc
