#include <cstdio>

#include "harness/cli/cli.h"

namespace glc {

int cmd_render(const Args&) {
  std::fprintf(stderr, "glconform render: not implemented in this build\n");
  return 2;
}

}  // namespace glc
