// The command line of `glconform explore` (docs/explore.md).
#pragma once

#include "harness/cli/cli.h"
#include "harness/explore/explore.h"

namespace glc {

// Throws std::invalid_argument naming the option and what was expected; backend names are
// checked against the catalog, so a misspelt one is bad input before anything renders.
ExploreOptions parse_explore_options(const Args& args);

// "90", "90s", "10m", "1h" -> seconds; throws std::invalid_argument naming `option`.
double parse_duration(const std::string& option, const std::string& text);

}  // namespace glc
