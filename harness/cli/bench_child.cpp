#include "harness/cli/bench_child.h"

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "harness/backends/catalog.h"
#include "harness/backends/child_process.h"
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

std::vector<double> read_times(const std::string& path) {
  std::ifstream in(path);
  std::vector<double> seconds;
  for (double s = 0; in >> s;) seconds.push_back(s);
  return seconds;
}

TimedRender collect(int status, const std::string& dir, int repeat,
                    const std::string& child_stderr) {
  if (WIFSIGNALED(status)) return failed(Kind::crash, signal_text(status) + "\n" + child_stderr);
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

void write_times(const std::string& path, const std::vector<double>& seconds) {
  std::ofstream out(path);
  out.precision(9);
  for (const double s : seconds) out << s << "\n";
  if (!out) throw std::runtime_error(path + ": cannot write the times");
}

}  // namespace

TimedRender time_in_child(const std::string& case_path, const std::string& backend, int repeat,
                          const std::optional<FramebufferSize>& size) {
  const TempDir dir("glconform-bench");
  if (dir.path().empty()) return failed(Kind::other, "cannot make a temporary directory");
  const double timeout = kSecondsPerRender * (repeat + 1);
  const ChildOutcome child =
      run_child(child_arguments(case_path, backend, repeat, size, dir.path()),
                child_environment(backend, std::nullopt), dir.path(), timeout);
  if (!child.start_error.empty()) return failed(Kind::other, child.start_error);
  if (!child.wait_status)
    return failed(Kind::timeout,
                  "no result after " + std::to_string(timeout) + " s; the timing child was killed");
  return collect(*child.wait_status, dir.path(), repeat, child.stderr_text);
}

int bench_worker(const Args& args) {
  if (!die_with_parent()) return 1;
  BenchWorkerArgs w;
  LoadedCase loaded;
  try {
    w = parse_bench_worker_args(args);
    loaded = load_case(w.case_path, "cases", backend_vocabulary());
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
    limit_own_address_space(kAddressSpaceMib);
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
