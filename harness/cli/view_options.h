// The command line of `glconform view` (docs/architecture.md "Command line").
#pragma once

#include <optional>
#include <string>

#include "harness/cli/cli.h"

namespace glc {

struct ViewOptions {
  std::string case_path;
  std::string backend = "reference";
  std::optional<int> frames;  // set: draw this many frames, then exit 0 (for scripts and tests)
  std::string screenshot;     // set: write what the window shows, as a PNG, on exit
  bool diff = false;          // start in the diff view (as if D had been pressed)
};

// Throws std::invalid_argument naming the option and what was expected.
ViewOptions parse_view_options(const Args& args);

}  // namespace glc
