// glconform render CASE --backend B -o OUT.png [--timeout S] [--egl-device N]
//
// Exit 0: OUT.png written. 2: bad input (the case's FILE:LINE:COL: message, or a bad option),
// nothing written. 3: the backend is not supported here (the reason on stderr). 1: any other
// failure (GL error, shader compile error, crash, timeout), the message on stderr.
//
// Every backend, the reference too, renders in a child process, a worker, under the time limit
// and the address-space bound (harness/isolation/isolated_render.h).
#include <cstdio>
#include <string>

#include "harness/backends/catalog.h"
#include "harness/case/load_case.h"
#include "harness/cli/bad_input.h"
#include "harness/cli/cli.h"
#include "harness/cli/render_args.h"
#include "harness/image/png_io.h"
#include "harness/isolation/render_info.h"

namespace glc {
namespace {

constexpr int kOk = 0, kFailed = 1, kBadInput = 2, kNotSupported = 3;

int usage(const std::string& problem) {
  std::fprintf(stderr,
               "glconform render: %s\nusage: glconform render CASE --backend B -o OUT.png "
               "[--timeout S] [--egl-device N]\n",
               problem.c_str());
  return kBadInput;
}

int report(const RenderArgs& args, const RenderResult& result) {
  if (result.failure) {
    std::fprintf(stderr, "%s: %s: %s\n", args.backend.c_str(),
                 failure_kind_name(result.failure->kind), result.failure->message.c_str());
    return result.failure->kind == RenderFailure::Kind::not_supported ? kNotSupported : kFailed;
  }
  write_png(args.output, *result.image);
  std::printf("%s: %s | %s | %.4f s\n", args.backend.c_str(), result.renderer.c_str(),
              result.version.c_str(), result.seconds);
  return kOk;
}

}  // namespace

int cmd_render(const Args& argv) {
  RenderArgs args;
  if (const std::string problem = parse_render_args(argv, args); !problem.empty())
    return usage(problem);
  if (!backend_for(args)) return usage(unknown_backend(args.backend));
  LoadedCase loaded;
  if (const auto exit = bad_input_exit(
          "render", "", [&] { loaded = load_case(args.case_path, "cases", backend_vocabulary()); }))
    return *exit;
  print_warnings(loaded.warnings);
  try {
    return report(args, render_isolated(args.case_path, args.backend, args.isolation));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glconform render: %s\n", e.what());
    return kFailed;
  }
}

}  // namespace glc
