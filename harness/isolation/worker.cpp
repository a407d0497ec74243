#include "harness/isolation/worker.h"

#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "harness/backends/catalog.h"
#include "harness/backends/context_reuse.h"
#include "harness/builtins/builtin_readback.h"
#include "harness/builtins/readback_file.h"
#include "harness/case/load_case.h"
#include "harness/image/raw_image.h"
#include "harness/isolation/child_process.h"
#include "harness/isolation/render_case.h"
#include "harness/isolation/render_info.h"
#include "harness/isolation/timing.h"
#include "harness/isolation/worker_request.h"

namespace glc {
namespace {

constexpr int kOk = 0, kFailed = 1, kBadInput = 2, kNotSupported = 3;

void write_times(const std::string& path, const std::vector<double>& seconds) {
  std::ofstream out(path);
  out.precision(9);
  for (const double s : seconds) out << s << "\n";
  out.flush();
  if (!out) throw std::runtime_error(path + ": cannot write the times");
}

// The render or renders the request asks for, as one RenderResult (the last image, the first
// failure) and the timed seconds.
RenderResult render(Backend& backend, const Scene& scene, const WorkerRequest& request,
                    std::vector<double>& timed_seconds) {
  if (request.repeat == 0) return backend.render(scene);
  TimedRender t = time_renders(backend, scene, request.repeat);
  RenderResult r;
  r.failure = std::move(t.failure);
  r.renderer = t.renderer;
  r.image = std::move(t.image);
  timed_seconds = std::move(t.seconds);
  return r;
}

// The built-in state probe's side of the protocol: builtins.txt and info.txt.
int probe_builtin_state(const Scene& scene, const std::string& dir) {
  // In a fresh context, even in a serving worker: a kept context was seen to give another
  // gl_ModelViewProjectionMatrixInverse (projection/ortho after other cases; Mesa derives it
  // lazily), and the probe reads exactly such derived state (docs/workers.md).
  const bool kept = contexts_kept();
  keep_contexts(false);
  const ReadbackOrFailure r = read_builtin_state(scene);
  keep_contexts(kept);
  RenderResult info;
  info.failure = r.failure;
  if (r.readback) {
    info.renderer = r.readback->renderer;
    info.version = r.readback->version;
    write_builtin_readback(dir + "/builtins.txt", *r.readback);
  }
  write_render_info(dir + "/info.txt", info);
  if (!info.failure) return kOk;
  std::fprintf(stderr, "builtin-state: %s: %s\n", failure_kind_name(info.failure->kind),
               info.failure->message.c_str());
  return info.failure->kind == RenderFailure::Kind::not_supported ? kNotSupported : kFailed;
}

// One request, start to end: make the backend, load the case, render and leave the files.
// `limit_memory`: set RLIMIT_AS once the case is loaded, as a one-shot worker does (a serving
// worker set it when it started).
int handle_request(const WorkerRequest& request, bool limit_memory) {
  LoadedCase loaded;
  std::unique_ptr<Backend> backend;
  try {
    const RenderVariant variant{request.backend, request.softpipe_coverage,
                                request.smooth_quad_diagonal};
    BackendRequest wanted{request.backend, variant.coverage_profile()};
    wanted.egl_device = request.egl_device;
    backend = make_backend(wanted);
    if (!backend) throw std::invalid_argument(unknown_backend(request.backend));
    loaded = load_case(request.case_path, "cases", backend_vocabulary());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glconform worker: %s\n", e.what());
    return kBadInput;
  }
  apply_size(loaded.scene, request.size);
  try {
    if (limit_memory) limit_own_address_space(request.address_space_mib);  // before Mesa
    const std::string dir = request.result_dir;
    if (request.builtin_state) return probe_builtin_state(loaded.scene, dir);
    std::vector<double> timed_seconds;
    const RenderResult result = render(*backend, loaded.scene, request, timed_seconds);
    if (!result.failure) {
      if (request.repeat > 0) write_times(dir + "/times.txt", timed_seconds);
      write_raw_image(dir + "/image.rgba", *result.image);
    }
    write_render_info(dir + "/info.txt", result);
    if (!result.failure) return kOk;
    std::fprintf(stderr, "%s: %s: %s\n", request.backend.c_str(),
                 failure_kind_name(result.failure->kind), result.failure->message.c_str());
    return result.failure->kind == RenderFailure::Kind::not_supported ? kNotSupported : kFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glconform worker: %s\n", e.what());
    return kFailed;
  }
}

// A serving worker ends when its parent does, even mid-render (an endless shader): a thread
// waits for the request socket's other end to close. PR_SET_PDEATHSIG cannot be used here: it
// fires when the parent's thread that started the worker ends, and a worker outlives the thread
// that first needed it (docs/workers.md).
void end_with_parent() {
  std::thread([] {
    pollfd watched{0, POLLRDHUP, 0};
    while (poll(&watched, 1, -1) < 0 && errno == EINTR) {
    }
    _exit(kFailed);
  }).detach();
}

// The serving loop: one request a line on stdin, one answer a request on kWorkerAnswerFd.
int serve(long address_space_mib) {
  limit_own_address_space(address_space_mib);  // before Mesa is loaded
  end_with_parent();
  keep_contexts(true);  // a GL context serves render after render (context_reuse.h)
  std::string line;
  while (std::getline(std::cin, line)) {
    int code = kBadInput;
    try {
      code = handle_request(parse_request_line(line), false);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "glconform worker: %s\n", e.what());
    }
    std::fflush(stdout);
    const std::string answer = answer_line(code);
    if (write(kWorkerAnswerFd, answer.data(), answer.size()) != static_cast<ssize_t>(answer.size()))
      return kFailed;
  }
  return kOk;
}

}  // namespace

int worker_main(const std::vector<std::string>& args) {
  WorkerRequest request;
  try {
    if (const std::optional<long> mib = parse_serve_arguments(args)) return serve(*mib);
    if (!die_with_parent()) return kFailed;
    request = parse_worker_arguments(args);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glconform worker: %s\n", e.what());
    return kBadInput;
  }
  return handle_request(request, true);
}

}  // namespace glc
