// The one protocol between glconform and its render workers (docs/architecture.md "Isolation of
// Mesa renders"). The parent starts `PROGRAM worker CASE --backend B --result DIR [--repeat N]
// [--size WxH] [--address-space-mib N] [--egl-device N] [--coverage softpipe]
// [--quads v0-v2|v1-v3] [--probe builtin-state]`, PROGRAM being
// glconform-worker beside the executable (it starts without OpenImageIO) or glconform itself; the
// worker leaves in DIR
//   info.txt     status, renderer, version, seconds, message (render_info.h);
//   image.rgba   the (last) image (harness/image/raw_image.h);
//   times.txt    with --repeat N: one line of seconds per timed render, the warm-up left out;
//   builtins.txt with --probe builtin-state, instead of the image: the GL's built-in uniforms at
//                each draw (harness/builtins/readback_file.h), read in the backend's environment.
// The arguments are built and parsed here only, so the child accepts exactly what the parent
// passes.
//
// A persistent worker (docs/workers.md) is started as `PROGRAM worker --serve
// --address-space-mib N` and reads one request a line on stdin: the same arguments, each
// escaped (\\ \t \n) and separated by tabs. Once a request's files are in its DIR it answers
// `done CODE` on file descriptor 3, CODE being what a one-shot worker would have exited with.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "harness/isolation/timing.h"
#include "reference_impl/coverage_profile.h"

namespace glc {

struct WorkerRequest {
  std::string case_path;
  std::string backend;
  std::string result_dir;
  int repeat = 0;                       // 0: render once; N: one warm-up, then N timed renders
  std::optional<FramebufferSize> size;  // overrides the case's `size`
  long address_space_mib = 4096;        // the worker's RLIMIT_AS, set before Mesa is loaded
  std::optional<int> egl_device;        // egl only: render on EGL device N
  bool softpipe_coverage = false;       // a reference only: with softpipe's coverage rules
  bool builtin_state = false;           // probe the built-in uniforms instead of rendering
  // A reference only: split smooth quads along this diagonal, not the coverage profile's own.
  std::optional<QuadDiagonal> smooth_quad_diagonal{};
};

// The arguments after `PROGRAM worker`.
std::vector<std::string> worker_arguments(const WorkerRequest& request);

// The inverse of worker_arguments. Throws std::invalid_argument naming what is wrong.
WorkerRequest parse_worker_arguments(const std::vector<std::string>& args);

// The persistent worker's side: the arguments after `PROGRAM worker`, and the request lines.
inline constexpr int kWorkerAnswerFd = 3;  // where a serving worker writes `done CODE`
std::vector<std::string> serve_arguments(long address_space_mib);
// Whether `args` (after `PROGRAM worker`) start a serving worker; its RLIMIT_AS in MiB if so.
std::optional<long> parse_serve_arguments(const std::vector<std::string>& args);

// One request as one line (no '\n' in it) and back; parse_request_line throws
// std::invalid_argument as parse_worker_arguments does.
std::string request_line(const WorkerRequest& request);
WorkerRequest parse_request_line(const std::string& line);

// "done 0\n"; parse_answer_line("done 0") -> 0, nullopt for anything else.
std::string answer_line(int code);
std::optional<int> parse_answer_line(const std::string& line);

// "512x512" -> {512, 512}; each side a whole number in 1..8192, as a case's `size` is.
// Throws std::invalid_argument naming `option`.
FramebufferSize parse_size(const std::string& option, const std::string& text);

}  // namespace glc
