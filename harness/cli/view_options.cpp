#include "harness/cli/view_options.h"

#include <stdexcept>

#include "harness/backends/backend.h"
#include "harness/cli/render_args.h"

namespace glc {
namespace {

int parse_frames(const std::string& text) {
  std::size_t used = 0;
  int value = 0;
  try {
    value = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || value < 1)
    throw std::invalid_argument("--frames must be a whole number >= 1, got '" + text + "'");
  return value;
}

}  // namespace

ViewOptions parse_view_options(const Args& args) {
  ViewOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (!args[i].starts_with("-")) {
      if (!o.case_path.empty())
        throw std::invalid_argument("one case at a time, got '" + o.case_path + "' and '" +
                                    args[i] + "'");
      o.case_path = args[i];
      continue;
    }
    if (args[i] == "--diff") {
      o.diff = true;
      continue;
    }
    std::string a = args[i], v;
    if (const std::size_t eq = a.find('='); a.starts_with("--") && eq != std::string::npos) {
      v = a.substr(eq + 1);
      a.resize(eq);
    } else if (i + 1 == args.size()) {
      throw std::invalid_argument(a + " needs a value");
    } else {
      v = args[++i];
    }
    if (a == "--backend")
      o.backend = v;
    else if (a == "--frames")
      o.frames = parse_frames(v);
    else if (a == "--screenshot")
      o.screenshot = v;
    else
      throw std::invalid_argument("unknown option '" + a + "'");
  }
  if (o.case_path.empty()) throw std::invalid_argument("CASE is required");
  if (!make_backend(o.backend))
    throw std::invalid_argument("unknown backend '" + o.backend +
                                "' (known: " + known_backend_list() + ")");
  return o;
}

}  // namespace glc
