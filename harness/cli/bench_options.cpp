#include "harness/cli/bench_options.h"

#include <algorithm>
#include <stdexcept>

#include "harness/backends/backend.h"
#include "harness/cli/option_tokens.h"
#include "harness/cli/render_args.h"

namespace glc {
namespace {

constexpr int kMaxSide = 8192;  // the loader's limit on `size` (cases/README.md)

// Only the nine built-in names: a user's glsl:VERT,FRAG pair has no double reference of its own
// shading to measure accuracy against, so it is graded, not benchmarked.
void check_backend(const std::string& name) {
  const auto& names = known_backend_names();
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw std::invalid_argument("unknown backend '" + name + "' (known: " + known_backend_list() +
                                ")");
}

}  // namespace

FramebufferSize parse_size(const std::string& option, const std::string& text) {
  const std::size_t x = text.find('x');
  const std::string expected = option + " must be WxH with each side in 1.." +
                               std::to_string(kMaxSide) + " (e.g. 512x512), got '" + text + "'";
  if (x == std::string::npos) throw std::invalid_argument(expected);
  FramebufferSize size;
  try {
    size = {parse_positive_int(option, text.substr(0, x)),
            parse_positive_int(option, text.substr(x + 1))};
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument(expected);
  }
  if (size.width > kMaxSide || size.height > kMaxSide) throw std::invalid_argument(expected);
  return size;
}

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

BenchWorkerArgs parse_bench_worker_args(const Args& args) {
  BenchWorkerArgs w;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (!args[i].starts_with("-")) {
      w.case_path = args[i];
      continue;
    }
    if (i + 1 == args.size()) throw std::invalid_argument(args[i] + " needs a value");
    const std::string& a = args[i];
    const std::string& v = args[++i];
    if (a == "--backend")
      w.backend = v;
    else if (a == "--repeat")
      w.repeat = parse_positive_int(a, v);
    else if (a == "--size")
      w.size = parse_size(a, v);
    else if (a == "--result")
      w.result_dir = v;
    else
      throw std::invalid_argument("unknown option '" + a + "'");
  }
  if (w.case_path.empty() || w.backend.empty() || w.result_dir.empty())
    throw std::invalid_argument("the timing child needs CASE, --backend and --result");
  return w;
}

}  // namespace glc
