// glconform-worker: the child of an isolated render or timing run (harness/isolation/worker.h).
// It takes the arguments of `glconform worker` and writes the raw image format, and it is linked
// without the PNG code, so it starts without OpenImageIO's shared libraries.
#include <string>
#include <vector>

#include "harness/isolation/worker.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args.front() == "worker") args.erase(args.begin());
  return glc::worker_main(args);
}
