// The arguments of `glconform render` and of the render worker (isolated_render.h), shared by
// both so that the child accepts exactly what the parent passes.
#pragma once

#include <memory>
#include <string>

#include "harness/backends/backend.h"
#include "harness/backends/catalog.h"
#include "harness/backends/isolated_render.h"
#include "harness/cli/cli.h"

namespace glc {

struct RenderArgs {
  std::string case_path;
  std::string backend;
  std::string output;
  IsolationOptions isolation;
  bool worker = false;
  std::string info_path;
};

// "" on success, else what is wrong (for the usage message).
std::string parse_render_args(const Args& args, RenderArgs& out);

// The backend the arguments name (the EGL one on the chosen device), nullptr when unknown.
std::unique_ptr<Backend> backend_for(const RenderArgs& args);

}  // namespace glc
