// The command line of `glconform bench` (docs/architecture.md "Command line").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "harness/bench/bench_sweep.h"
#include "harness/cli/cli.h"

namespace glc {

// Throws std::invalid_argument naming the option and what was expected. Backend names are
// checked here, so a misspelt one is bad input before anything renders.
BenchOptions parse_bench_options(const Args& args);

}  // namespace glc
