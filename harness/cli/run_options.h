// The command line of `glconform run` (docs/architecture.md "Command line").
#pragma once

#include <string>

#include "harness/cli/cli.h"
#include "harness/suite/run_plan.h"
#include "harness/suite/runner.h"

namespace glc {

struct RunOptions {
  RunSelection selection;
  RunnerOptions runner;
};

// Throws std::invalid_argument with a message naming the option and what was expected.
RunOptions parse_run_options(const Args& args);

}  // namespace glc
