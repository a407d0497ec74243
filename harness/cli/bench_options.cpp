#include "harness/cli/bench_options.h"

#include <algorithm>
#include <stdexcept>

#include "harness/backends/backend.h"
#include "harness/backends/catalog.h"
#include "harness/cli/option_tokens.h"
#include "harness/isolation/worker_request.h"

namespace glc {
namespace {

// Only the nine built-in names: a user's glsl:VERT,FRAG pair has no double reference of its own
// shading to measure accuracy against, so it is graded, not benchmarked.
void check_backend(const std::string& name) {
  const auto& names = known_backend_names();
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw std::invalid_argument("unknown backend '" + name + "' (known: " + known_backend_list() +
                                ")");
}

}  // namespace

BenchOptions parse_bench_options(const Args& args) {
  BenchOptions o;
  for (const auto& [positional, a, v] : tokenize_options(args)) {
    if (positional) {
      o.cases.push_back(v);
      continue;
    }
    if (a == "--backends") {
      o.backends = split_commas(v);
      if (o.backends.empty()) throw std::invalid_argument("--backends needs at least one name");
      for (const std::string& b : o.backends) check_backend(b);
    } else if (a == "--repeat") {
      o.repeat = parse_positive_int(a, v);
    } else if (a == "--size") {
      o.size = parse_size(a, v);
    } else if (a == "--out") {
      o.out_dir = v;
    } else if (a == "--cases-root") {
      o.cases_root = v;
    } else {
      throw std::invalid_argument("unknown option '" + a + "'");
    }
  }
  if (o.backends.empty()) o.backends = known_backend_names();
  return o;
}

}  // namespace glc
