#include <cstdio>

#include "harness/cli/cli.h"

namespace glc {

int cmd_run(const Args&) {
  std::fprintf(stderr, "glconform run: not implemented in this build\n");
  return 2;
}

}  // namespace glc
