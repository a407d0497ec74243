#include <cstdio>

#include "harness/cli/cli.h"

namespace glc {

int cmd_grade(const Args&) {
  std::fprintf(stderr, "glconform grade: not implemented in this build\n");
  return 2;
}

}  // namespace glc
