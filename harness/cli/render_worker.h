// The child side of an isolated render (isolated_render.h): load the case, limit the address
// space, render in this process, and leave the side-channel info file and the image for the
// parent. Shared by `glconform render --worker` and the lean `glconform-worker` program.
#pragma once

#include "harness/cli/render_args.h"
#include "scene/image.h"

namespace glc {

using ImageWriter = void (*)(const std::string& path, const Image& image);

// Exit code as `glconform render` documents it. `write_image` writes the -o file.
int render_worker(const RenderArgs& args, ImageWriter write_image);

}  // namespace glc
