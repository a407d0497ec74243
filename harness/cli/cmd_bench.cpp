#include <cstdio>

#include "harness/cli/cli.h"

namespace glc {

int cmd_bench(const Args&) {
  std::fprintf(stderr, "glconform bench: not implemented in this build\n");
  return 2;
}

}  // namespace glc
