#include "harness/cli/coverage_options.h"

#include <stdexcept>

#include "harness/cli/option_tokens.h"

namespace glc {

CoverageOptions parse_coverage_options(const Args& args) {
  CoverageOptions o;
  for (const auto& [positional, a, v] : tokenize_options(args)) {
    if (positional) {
      o.paths.push_back(v);
    } else if (a == "--out") {
      if (v.empty()) throw std::invalid_argument("--out needs a folder");
      o.out_dir = v;
    } else if (a == "--cases-root") {
      o.cases_root = v;
    } else {
      throw std::invalid_argument("unknown option '" + a + "'");
    }
  }
  if (o.paths.empty()) o.paths.push_back(o.cases_root);
  return o;
}

}  // namespace glc
