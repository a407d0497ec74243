#include <cstdio>

#include "harness/cli/cli.h"

namespace glc {

int cmd_view(const Args&) {
  std::fprintf(stderr, "glconform view: not implemented in this build\n");
  return 2;
}

}  // namespace glc
