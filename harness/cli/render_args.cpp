#include "harness/cli/render_args.h"

#include <type_traits>

namespace glc {
namespace {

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

}  // namespace

// "" on success, else what is wrong.
std::string parse_render_args(const Args& args, RenderArgs& out) {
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

std::unique_ptr<Backend> backend_for(const RenderArgs& args) {
  BackendRequest request{args.backend};
  request.egl_device = args.isolation.egl_device;
  return make_backend(request);
}

}  // namespace glc
