#include "harness/cli/render_args.h"

#include "harness/backends/catalog.h"
#include "harness/cli/option_tokens.h"
#include "harness/text/numbers.h"

namespace glc {
// "" on success, else what is wrong.
std::string parse_render_args(const Args& args, RenderArgs& out) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size();
    auto value = [&]() -> const std::string& { return args[++i]; };
    if ((a == "--backend" || a == "-b") && has_value) {
      out.backend = value();
    } else if ((a == "-o" || a == "--output") && has_value) {
      out.output = value();
    } else if (a == "--timeout" && has_value) {
      try {
        out.isolation.timeout_seconds = parse_timeout(a, value());
      } catch (const std::invalid_argument& e) {
        return e.what();
      }
    } else if (a == "--egl-device" && has_value) {
      const std::optional<long> device = whole_number(value());
      if (!device || *device < 0)
        return "--egl-device expects a device index (0, 1, ...), got '" + args[i] + "'";
      out.isolation.egl_device = static_cast<int>(*device);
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

std::unique_ptr<Backend> backend_for(const RenderArgs& args) {
  BackendRequest request{args.backend};
  request.egl_device = args.isolation.egl_device;
  return make_backend(request);
}

}  // namespace glc
