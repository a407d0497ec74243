#include "harness/isolation/isolated_render.h"

#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/backends/catalog.h"
#include "harness/builtins/readback_file.h"
#include "harness/image/png_io.h"
#include "harness/image/raw_image.h"
#include "harness/isolation/child_process.h"
#include "harness/isolation/job_slots.h"
#include "harness/isolation/render_info.h"
#include "harness/isolation/worker_pool.h"
#include "harness/isolation/worker_process.h"
#include "harness/isolation/worker_request.h"

extern char** environ;

namespace glc {
namespace {

namespace fs = std::filesystem;
using Kind = RenderFailure::Kind;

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

bool starts_with(const std::string& s, const char* prefix) {
  return s.rfind(prefix, 0) == 0;
}

// What one worker left: its info file and image for a normal exit, its stderr otherwise. The
// worker writes the raw image format; a stand-in program (a test's) may leave a PNG instead.
// With --probe builtin-state the worker leaves builtins.txt instead of an image.
RenderResult collect(int status, const std::string& dir, const std::string& child_stderr,
                     bool builtin_state, std::optional<BuiltinReadback>& readback) {
  if (WIFSIGNALED(status))
    return failure(Kind::crash, with_stderr(signal_text(status), child_stderr));
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::optional<RenderResult> info = read_render_info(dir + "/info.txt");
  if (!info)
    return failure(Kind::other, with_stderr("the render exited with code " + std::to_string(code) +
                                                " and left no result",
                                            child_stderr));
  // A worker that reported success and then exited nonzero (a sanitizer's report at exit, such
  // as LeakSanitizer's) has failed; without this its result would hold neither image nor failure.
  if (code != 0 && !info->failure)
    return failure(Kind::other, with_stderr("the render reported success, then exited with code " +
                                                std::to_string(code),
                                            child_stderr));
  if (!info->failure && builtin_state) {
    readback = read_builtin_readback(dir + "/builtins.txt");
    if (!readback)
      info->failure = RenderFailure{Kind::other, "the probe left no readable builtins.txt"};
    return *info;
  }
  if (!info->failure) {
    try {
      const std::string raw = dir + "/image.rgba";
      info->image = fs::exists(raw) ? read_raw_image(raw) : read_png(dir + "/image.png");
    } catch (const std::exception& e) {
      info->failure = RenderFailure{Kind::other, e.what()};
    }
  }
  return *info;
}

struct WorkerResult {
  RenderResult result;
  std::vector<double> timed_seconds;          // with a repeat: each timed render's
  std::optional<BuiltinReadback> readback{};  // with --probe builtin-state
};

std::vector<double> read_times(const std::string& path) {
  std::ifstream in(path);
  std::vector<double> seconds;
  for (double s = 0; in >> s;) seconds.push_back(s);
  return seconds;
}

RenderResult timed_out(double timeout, const std::string& child_stderr) {
  return failure(Kind::timeout, with_stderr("no result after " + seconds_text(timeout) +
                                                " s; the render was killed",
                                            child_stderr));
}

// Whether a worker that answered `code` with `result` may take the next render: after a
// success, a bad case, a backend that cannot render here, a compile or a GL error, yes (the
// next render gets a fresh context); after a failure of the worker itself (out of memory, a
// file it could not write) it is ended.
bool may_serve_again(int code, const RenderResult& result) {
  if (code == 0 || code == 2 || code == 3) return true;
  return code == 1 && result.failure &&
         (result.failure->kind == Kind::compile_error || result.failure->kind == Kind::gl_error);
}

// The render asked of a persistent worker of the pool (worker_pool.h), its files in `dir`.
WorkerResult ask_pooled_worker(const WorkerRequest& request, const IsolationOptions& options,
                               double timeout, const std::string& dir) {
  WorkerKey key;
  key.program = options.program.empty() ? default_worker_program() : options.program;
  key.env = child_environment(request.backend, options.egl_device);
  add_worker_sanitizer_options(key.env, options.address_space_mib);
  key.address_space_mib = options.address_space_mib;
  std::string error;
  std::unique_ptr<WorkerProcess> worker = WorkerPool::instance().take(key, error);
  if (!worker) return {failure(Kind::other, error), {}, {}};
  bool stepped_aside = false;
  const WorkerAnswer answer =
      worker->ask(request_line(request), timeout, kBackgroundGraceSeconds, [&] {
        stepped_aside = JobSlots::step_aside();
        if (stepped_aside) worker->lower_priority();
      });
  if (stepped_aside) JobSlots::step_back();
  if (answer.ended == WorkerAnswer::Ended::timed_out)
    return {timed_out(timeout, answer.stderr_text), {}, {}};
  WorkerResult w;
  const int status = answer.ended == WorkerAnswer::Ended::answered ? W_EXITCODE(answer.code, 0)
                                                                   : answer.wait_status;
  w.result = collect(status, dir, answer.stderr_text, request.builtin_state, w.readback);
  if (answer.ended == WorkerAnswer::Ended::answered && may_serve_again(answer.code, w.result))
    WorkerPool::instance().give_back(key, std::move(worker));
  return w;
}

// The render asked of a worker started for it alone (the one-shot form of worker_request.h).
WorkerResult run_one_shot_worker(const WorkerRequest& request, const IsolationOptions& options,
                                 double timeout, const std::string& dir) {
  std::vector<std::string> args = {
      options.program.empty() ? default_worker_program() : options.program, "worker"};
  for (std::string& a : worker_arguments(request)) args.push_back(std::move(a));
  std::vector<std::string> env = child_environment(request.backend, options.egl_device);
  add_worker_sanitizer_options(env, options.address_space_mib);
  const ChildOutcome child = run_child(std::move(args), std::move(env), dir, timeout);
  if (!child.start_error.empty()) return {failure(Kind::other, child.start_error), {}, {}};
  if (!child.wait_status) return {timed_out(timeout, child.stderr_text), {}, {}};
  WorkerResult w;
  w.result = collect(*child.wait_status, dir, child.stderr_text, request.builtin_state, w.readback);
  return w;
}

bool persistent(const IsolationOptions& options, const WorkerRequest& request) {
  // Timing runs keep a worker of their own: their warm-up is part of what they measure.
  if (request.repeat > 0) return false;
  return options.persistent.value_or(options.program.empty());
}

// Renders `request` in a worker (its result_dir a fresh TempDir), waiting at most `timeout`.
WorkerResult run_worker(WorkerRequest request, const IsolationOptions& options, double timeout) {
  if (find_backend(request.backend) == nullptr)
    return {failure(Kind::other, unknown_backend(request.backend)), {}, {}};
  const TempDir dir("glconform-render");
  if (dir.path().empty())
    return {failure(Kind::other, "cannot make a temporary directory"), {}, {}};
  request.result_dir = dir.path();
  request.address_space_mib = options.address_space_mib;
  request.egl_device = options.egl_device;
  const auto start = std::chrono::steady_clock::now();
  WorkerResult w = persistent(options, request)
                       ? ask_pooled_worker(request, options, timeout, dir.path())
                       : run_one_shot_worker(request, options, timeout, dir.path());
  if (w.result.failure && w.result.failure->kind == Kind::timeout) return w;
  if (w.result.seconds == 0)
    w.result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (request.repeat > 0 && !w.result.failure) {
    w.timed_seconds = read_times(dir.path() + "/times.txt");
    if (static_cast<int>(w.timed_seconds.size()) != request.repeat)
      w.result =
          failure(Kind::other, "the worker reported " + std::to_string(w.timed_seconds.size()) +
                                   " times, expected " + std::to_string(request.repeat));
  }
  return w;
}

}  // namespace

std::string default_worker_program() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path worker = self.parent_path() / "glconform-worker";
    if (fs::exists(worker, ec)) return worker.string();
    // glconform itself answers `worker`; any other program (a test) uses the build's worker.
    if (self.filename() != "glconform" && fs::exists(GLC_BUILT_WORKER, ec)) return GLC_BUILT_WORKER;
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
  WorkerRequest request;
  request.case_path = case_path;
  request.backend = backend;
  return render_isolated(std::move(request), options);
}

RenderResult render_isolated(WorkerRequest request, const IsolationOptions& options) {
  return run_worker(std::move(request), options, options.timeout_seconds).result;
}

ReadbackOrFailure probe_builtin_state_isolated(const std::string& case_path,
                                               const IsolationOptions& options) {
  WorkerRequest request;
  request.case_path = case_path;
  request.backend = std::string(kBuiltinProbeBackend);
  request.builtin_state = true;
  WorkerResult w = run_worker(std::move(request), options, options.timeout_seconds);
  ReadbackOrFailure out;
  if (w.result.failure) {
    out.failure = std::move(w.result.failure);
    return out;
  }
  out.readback = std::move(w.readback);
  out.readback->renderer = w.result.renderer;
  out.readback->version = w.result.version;
  return out;
}

TimedRender time_isolated(const std::string& case_path, const std::string& backend, int repeat,
                          const std::optional<FramebufferSize>& size,
                          const IsolationOptions& options) {
  WorkerRequest request;
  request.case_path = case_path;
  request.backend = backend;
  request.repeat = repeat;
  request.size = size;
  WorkerResult w = run_worker(std::move(request), options, options.timeout_seconds * (repeat + 1));
  TimedRender t;
  if (w.result.failure) {
    t.failure = std::move(w.result.failure);
    return t;
  }
  t.renderer = w.result.renderer;
  t.seconds = std::move(w.timed_seconds);
  t.image = std::move(w.result.image);
  return t;
}

}  // namespace glc
