#include <cstdio>

#include "harness/cli/cli.h"

namespace glc {

int cmd_goldens(const Args&) {
  std::fprintf(stderr, "glconform goldens: not implemented in this build\n");
  return 2;
}

}  // namespace glc
