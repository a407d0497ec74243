#include "harness/cli/stability_options.h"

#include <algorithm>
#include <stdexcept>

#include "harness/cli/option_tokens.h"
#include "harness/stability/stability_case.h"

namespace glc {

StabilityOptions parse_stability_options(const Args& args) {
  StabilityOptions o;
  bool none = false;
  for (const auto& [positional, a, v] : tokenize_options(args)) {
    if (positional) {
      o.cases.push_back(v);
    } else if (a == "--backends") {
      none = v == "none";
      if (none) continue;
      o.backends = split_commas(v);
      if (o.backends.empty()) throw std::invalid_argument("--backends needs at least one name");
      const std::vector<std::string> mesa = mesa_backend_names();
      for (const std::string& b : o.backends) {
        if (std::find(mesa.begin(), mesa.end(), b) != mesa.end()) continue;
        std::string list;
        for (const std::string& m : mesa) list += (list.empty() ? "" : ", ") + m;
        throw std::invalid_argument("--backends: '" + b +
                                    "' is not a Mesa backend (known: " + list + ", or none)");
      }
    } else if (a == "--out") {
      o.out = v;
    } else if (a == "--cases-root") {
      o.cases_root = v;
    } else {
      throw std::invalid_argument("unknown option '" + a + "'");
    }
  }
  if (!none && o.backends.empty()) o.backends = mesa_backend_names();
  if (o.cases.empty()) o.cases.push_back(o.cases_root + "/extremes");
  return o;
}

}  // namespace glc
