// The command line of `glconform coverage` (docs/architecture.md "Command line").
#pragma once

#include <string>
#include <vector>

#include "harness/cli/cli.h"

namespace glc {

struct CoverageOptions {
  std::vector<std::string> paths;  // case files or folders; default: the cases root
  std::string out_dir;             // empty: write no files
  std::string cases_root = "cases";
};

// Throws std::invalid_argument naming the option and what was expected.
CoverageOptions parse_coverage_options(const Args& args);

}  // namespace glc
