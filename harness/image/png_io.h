// PNG reading and writing through OpenImageIO. Files are top row first (docs/case-format.md
// "Images"); Image is in GL window order, so rows are flipped here and nowhere else. Alpha is
// kept unassociated so bytes round-trip exactly (docs/mesa-notes.md "Libraries").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/image.h"

namespace glc {

// Encodes the RGBA8 pixels in memory and writes them with write_file_atomically
// (atomic_file.h): a PNG that cannot be written completely never appears under `path`, and
// whatever was there stays. Throws std::runtime_error naming the path and the OS error (or
// OpenImageIO's message) on failure.
void write_png(const std::string& path, const Image& image);

// Writes a one-channel mask (0/1 values scaled to 0/255), GL window order in, top row first out,
// as write_png writes.
void write_mask_png(const std::string& path, int width, int height,
                    const std::vector<std::uint8_t>& mask);

// Reads any RGBA/RGB/grey 8-bit PNG into an Image (missing channels: grey replicated, alpha
// 255). Throws std::runtime_error on a missing or unreadable file.
Image read_png(const std::string& path);

}  // namespace glc
