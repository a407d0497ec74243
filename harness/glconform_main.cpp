#include "harness/cli/cli.h"

int main(int argc, char** argv) {
  return glc::cli_main(argc, argv);
}
