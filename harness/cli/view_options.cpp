#include "harness/cli/view_options.h"

#include <stdexcept>

#include "harness/backends/backend.h"
#include "harness/backends/catalog.h"
#include "harness/cli/option_tokens.h"

namespace glc {

ViewOptions parse_view_options(const Args& args) {
  ViewOptions o;
  for (const auto& [positional, a, v] : tokenize_options(args, {"--diff"})) {
    if (positional) {
      if (!o.case_path.empty())
        throw std::invalid_argument("one case at a time, got '" + o.case_path + "' and '" + v +
                                    "'");
      o.case_path = v;
    } else if (a == "--diff")
      o.diff = true;
    else if (a == "--backend")
      o.backend = v;
    else if (a == "--frames")
      o.frames = parse_positive_int(a, v);
    else if (a == "--screenshot")
      o.screenshot = v;
    else
      throw std::invalid_argument("unknown option '" + a + "'");
  }
  if (o.case_path.empty()) throw std::invalid_argument("CASE is required");
  if (!make_backend(o.backend)) throw std::invalid_argument(unknown_backend(o.backend));
  return o;
}

}  // namespace glc
