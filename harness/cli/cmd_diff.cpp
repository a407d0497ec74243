#include <cstdio>

#include "harness/cli/cli.h"

namespace glc {

int cmd_diff(const Args&) {
  std::fprintf(stderr, "glconform diff: not implemented in this build\n");
  return 2;
}

}  // namespace glc
