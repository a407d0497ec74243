// One render, or one timing run, of a case by one backend in a child process, so that a driver
// crash or an endless shader loop becomes a result (crash, timeout) instead of ending the suite
// (docs/architecture.md "backends/"). The child is a worker (worker_request.h has the protocol,
// worker.h the child's side), run with stdin from /dev/null, stdout and stderr into files, and
// GALLIUM_DRIVER (and, for EGL's default device, LIBGL_ALWAYS_SOFTWARE=1) set in its
// environment as the backend's catalog row says: Mesa reads them once per process.
//
// What every product calls, per case x backend:
//   if (needs_isolation(backend)) result = render_isolated(case_path, backend, options);
//   else                          result = make_backend(backend)->render(scene);
// Neither function throws for anything the child does; every outcome is a result.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "harness/backends/backend.h"
#include "harness/builtins/builtin_readback.h"
#include "harness/isolation/timing.h"
#include "harness/isolation/worker_request.h"

namespace glc {

// The most seconds one render may be given (`--timeout`, a rubric's `timeout`).
inline constexpr double kMaxTimeoutSeconds = 3600;

struct IsolationOptions {
  double timeout_seconds = 30;    // then the child is killed (SIGKILL): Kind::timeout
  long address_space_mib = 4096;  // the child's RLIMIT_AS (ASan: child_process.h)
  std::optional<int> egl_device;  // egl only: render on EGL device N
  // The child program: empty means glconform-worker beside this executable (which starts
  // without OpenImageIO), else this executable itself when it is glconform, else the worker
  // this build made (a test program). Tests may pass their own.
  std::string program;
  // Whether the render goes to a persistent worker of the pool (docs/workers.md). Unset: yes for
  // the default program, no for one given above (a stand-in may know only the one-shot form).
  // Timing runs (time_isolated) always start a worker of their own.
  std::optional<bool> persistent;
};

// The program an empty IsolationOptions::program stands for.
std::string default_worker_program();

// False for the reference backends, which need no GL and cannot crash a driver.
bool needs_isolation(const std::string& backend);

RenderResult render_isolated(const std::string& case_path, const std::string& backend,
                             const IsolationOptions& options = {});
// The same for a request that says more (a reference's coverage profile); its result_dir and
// the bounds are the options'.
RenderResult render_isolated(WorkerRequest request, const IsolationOptions& options = {});

// The backend whose environment (llvmpipe) the built-in state probe's worker runs in.
inline constexpr std::string_view kBuiltinProbeBackend = "osmesa";

// The built-in state probe (harness/builtins/) of a case in a worker, under the same bounds.
ReadbackOrFailure probe_builtin_state_isolated(const std::string& case_path,
                                               const IsolationOptions& options = {});

// One warm-up and `repeat` timed renders in one worker, so the warm-up warms what the timed
// renders then use; the deadline is the options' timeout for each of the repeat + 1 renders.
TimedRender time_isolated(const std::string& case_path, const std::string& backend, int repeat,
                          const std::optional<FramebufferSize>& size,
                          const IsolationOptions& options = {});

// The environment the child of `backend` runs with: the parent's, with GALLIUM_DRIVER and
// LIBGL_ALWAYS_SOFTWARE replaced as the backend needs.
std::vector<std::string> child_environment(const std::string& backend,
                                           std::optional<int> egl_device);

}  // namespace glc
