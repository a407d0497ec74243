// glconform-worker: the child of an isolated render (isolated_render.h). It takes the
// arguments of `glconform render --worker` and writes the raw image format (raw_image.h), and
// it is linked without the PNG code, so it starts without OpenImageIO's shared libraries.
#include <cstdio>
#include <string>

#include "harness/cli/render_args.h"
#include "harness/cli/render_worker.h"
#include "harness/image/raw_image.h"

int main(int argc, char** argv) {
  glc::Args args(argv + 1, argv + argc);
  if (!args.empty() && args.front() == "render") args.erase(args.begin());
  glc::RenderArgs parsed;
  if (const std::string problem = glc::parse_render_args(args, parsed); !problem.empty()) {
    std::fprintf(stderr, "glconform-worker: %s\n", problem.c_str());
    return 2;
  }
  if (!glc::is_raw_image_path(parsed.output)) {
    std::fprintf(stderr, "glconform-worker: -o must name a .rgba file, got '%s'\n",
                 parsed.output.c_str());
    return 2;
  }
  return glc::render_worker(parsed, glc::write_raw_image);
}
