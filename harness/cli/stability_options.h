// The command line of `glconform stability` (docs/stability.md).
#pragma once

#include <string>
#include <vector>

#include "harness/cli/cli.h"

namespace glc {

struct StabilityOptions {
  std::vector<std::string> cases;     // files or folders; empty: cases/extremes under the root
  std::vector<std::string> backends;  // Mesa backends; empty: every one (--backends none: none)
  std::string out = "stability.md";
  std::string cases_root = "cases";
};

// Throws std::invalid_argument naming the option and what was expected.
StabilityOptions parse_stability_options(const Args& args);

}  // namespace glc
