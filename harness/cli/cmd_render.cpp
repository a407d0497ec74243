// glconform render CASE --backend B -o OUT.png [--timeout S] [--egl-device N]
//
// Exit 0: OUT.png written. 2: bad input (the case's FILE:LINE:COL: message, or a bad option),
// nothing written. 3: the backend is not supported here (the reason on stderr). 1: any other
// failure (GL error, shader compile error, crash, timeout), the message on stderr.
//
// Mesa backends render in a child process (isolated_render.h) that runs this same command with
// the internal options --worker (render here), --info FILE (the side channel of
// render_info.h) and --address-space-mib N (its RLIMIT_AS).
#include <sys/resource.h>

#include <cstdio>
#include <optional>
#include <string>

#include "harness/backends/backend.h"
#include "harness/backends/isolated_render.h"
#include "harness/backends/mesa_backends.h"
#include "harness/backends/render_info.h"
#include "harness/case/load_case.h"
#include "harness/cli/cli.h"
#include "harness/image/png_io.h"

namespace glc {
namespace {

constexpr int kOk = 0, kFailed = 1, kBadInput = 2, kNotSupported = 3;

struct RenderArgs {
  std::string case_path;
  std::string backend;
  std::string output;
  IsolationOptions isolation;
  bool worker = false;
  std::string info_path;
};

int usage(const std::string& problem) {
  std::fprintf(stderr,
               "glconform render: %s\nusage: glconform render CASE --backend B -o OUT.png "
               "[--timeout S] [--egl-device N]\n",
               problem.c_str());
  return kBadInput;
}

template <typename T>
bool parse_number(const std::string& text, T& value) {
  std::size_t used = 0;
  try {
    if constexpr (std::is_same_v<T, double>)
      value = std::stod(text, &used);
    else
      value = static_cast<T>(std::stol(text, &used));
  } catch (const std::exception&) {
    return false;
  }
  return used == text.size();
}

// "" on success, else what is wrong.
std::string parse(const Args& args, RenderArgs& out) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size();
    auto value = [&]() -> const std::string& { return args[++i]; };
    if (a == "--worker") {
      out.worker = true;
    } else if ((a == "--backend" || a == "-b") && has_value) {
      out.backend = value();
    } else if ((a == "-o" || a == "--output") && has_value) {
      out.output = value();
    } else if (a == "--info" && has_value) {
      out.info_path = value();
    } else if (a == "--timeout" && has_value) {
      if (!parse_number(value(), out.isolation.timeout_seconds) ||
          out.isolation.timeout_seconds <= 0)
        return "--timeout expects a positive number of seconds, got '" + args[i] + "'";
    } else if (a == "--address-space-mib" && has_value) {
      if (!parse_number(value(), out.isolation.address_space_mib) ||
          out.isolation.address_space_mib <= 0)
        return "--address-space-mib expects a positive number, got '" + args[i] + "'";
    } else if (a == "--egl-device" && has_value) {
      int device = 0;
      if (!parse_number(value(), device) || device < 0)
        return "--egl-device expects a device index (0, 1, ...), got '" + args[i] + "'";
      out.isolation.egl_device = device;
    } else if (a.rfind("-", 0) == 0) {
      return "unknown or incomplete option '" + a + "'";
    } else if (out.case_path.empty()) {
      out.case_path = a;
    } else {
      return "one case at a time, got '" + out.case_path + "' and '" + a + "'";
    }
  }
  if (out.case_path.empty()) return "no CASE given";
  if (out.backend.empty()) return "no --backend given";
  if (out.output.empty()) return "no -o OUT.png given";
  return "";
}

std::string known_names() {
  std::string names;
  for (const std::string& n : known_backend_names()) names += (names.empty() ? "" : ", ") + n;
  return names + ", glsl:VERT,FRAG";
}

std::unique_ptr<Backend> backend_for(const RenderArgs& args) {
  if (args.backend == "egl" && args.isolation.egl_device)
    return make_egl_backend(args.isolation.egl_device);
  return make_backend(args.backend);
}

// The child limits its own address space before Mesa is loaded.
void limit_address_space(long mib) {
  const rlim_t bytes = static_cast<rlim_t>(mib) * 1024 * 1024;
  const rlimit limit{bytes, bytes};
  setrlimit(RLIMIT_AS, &limit);
}

RenderResult render_here(const RenderArgs& args, const Scene& scene) {
  if (args.worker) limit_address_space(args.isolation.address_space_mib);
  return backend_for(args)->render(scene);
}

int report(const RenderArgs& args, const RenderResult& result) {
  if (!args.info_path.empty()) write_render_info(args.info_path, result);
  if (result.failure) {
    std::fprintf(stderr, "%s: %s: %s\n", args.backend.c_str(),
                 failure_kind_name(result.failure->kind), result.failure->message.c_str());
    return result.failure->kind == RenderFailure::Kind::not_supported ? kNotSupported : kFailed;
  }
  write_png(args.output, *result.image);
  if (!args.worker)
    std::printf("%s: %s | %s | %.4f s\n", args.backend.c_str(), result.renderer.c_str(),
                result.version.c_str(), result.seconds);
  return kOk;
}

}  // namespace

int cmd_render(const Args& argv) {
  RenderArgs args;
  if (const std::string problem = parse(argv, args); !problem.empty()) return usage(problem);
  if (!backend_for(args))
    return usage("unknown backend '" + args.backend + "' (known: " + known_names() + ")");
  LoadedCase loaded;
  try {
    loaded = load_case(args.case_path);
  } catch (const CaseError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kBadInput;
  }
  if (!args.worker)
    for (const CaseWarning& w : loaded.warnings)
      std::fprintf(stderr, "%s\n", w.to_string().c_str());
  try {
    const bool isolate = !args.worker && needs_isolation(args.backend);
    return report(args, isolate ? render_isolated(args.case_path, args.backend, args.isolation)
                                : render_here(args, loaded.scene));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glconform render: %s\n", e.what());
    return kFailed;
  }
}

}  // namespace glc
