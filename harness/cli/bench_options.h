// The command line of `glconform bench` (docs/architecture.md "Command line"), and of its timing
// child.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "harness/cli/cli.h"

namespace glc {

struct FramebufferSize {
  int width = 0;
  int height = 0;
};

struct BenchOptions {
  std::vector<std::string> cases;       // files or folders; empty: the built-in set (bench_cases.h)
  std::vector<std::string> backends;    // empty: every name of known_backend_names()
  int repeat = 5;                       // timed renders per case x backend, after one warm-up
  std::optional<FramebufferSize> size;  // overrides each case's `size`
  std::string out_dir = "bench";
  std::string cases_root = "cases";  // case names are paths under it without .yaml
};

// Throws std::invalid_argument naming the option and what was expected. Backend names are
// checked here, so a misspelt one is bad input before anything renders.
BenchOptions parse_bench_options(const Args& args);

// "512x512" -> {512, 512}; each side a whole number in 1..8192, as a case's `size` is.
FramebufferSize parse_size(const std::string& option, const std::string& text);

// The timing child's arguments (bench_child.h):
//   bench --worker CASE --backend B --repeat N [--size WxH] --result DIR
struct BenchWorkerArgs {
  std::string case_path;
  std::string backend;
  int repeat = 1;
  std::optional<FramebufferSize> size;
  std::string result_dir;
};

// `args` without the leading --worker. Throws std::invalid_argument.
BenchWorkerArgs parse_bench_worker_args(const Args& args);

}  // namespace glc
