// The arguments of `glconform render`.
#pragma once

#include <memory>
#include <string>

#include "harness/backends/backend.h"
#include "harness/cli/cli.h"
#include "harness/isolation/isolated_render.h"

namespace glc {

struct RenderArgs {
  std::string case_path;
  std::string backend;
  std::string output;
  IsolationOptions isolation;  // --timeout, --egl-device
};

// "" on success, else what is wrong (for the usage message).
std::string parse_render_args(const Args& args, RenderArgs& out);

// The backend the arguments name (the EGL one on the chosen device), nullptr when unknown.
std::unique_ptr<Backend> backend_for(const RenderArgs& args);

}  // namespace glc
