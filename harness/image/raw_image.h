// The image a render worker hands back to its parent (isolated_render.h): a header line
// "GLCRGBA8 WIDTH HEIGHT\n" and the RGBA8 bytes in GL window order. No compression and no
// image library, so the worker process starts without OpenImageIO's hundreds of shared
// libraries (0.34 s per start measured on this machine, against a few ms for the file itself).
#pragma once

#include <string>

#include "scene/image.h"

namespace glc {

// Throws std::runtime_error naming the path when the file cannot be written.
void write_raw_image(const std::string& path, const Image& image);

// Throws std::runtime_error naming the path when the file is missing, truncated or malformed.
Image read_raw_image(const std::string& path);

bool is_raw_image_path(const std::string& path);  // ends in ".rgba"

}  // namespace glc
