// What every backend produces for a Scene (docs/architecture.md): RGBA8, plus the edge and
// undefined masks where the backend knows them. Pixels are stored in GL window order: index (y *
// width + x), y counted up from the bottom as glReadPixels returns them. PNG writers flip to
// top-row-first.
#pragma once

#include <cstdint>
#include <vector>

namespace glc {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba8;  // 4 bytes per pixel
  // Optional masks; empty when a backend cannot provide them (Mesa gives only rgba8).
  std::vector<std::uint8_t> edge_mask;       // 1: within one pixel of a primitive edge
  std::vector<std::uint8_t> undefined_mask;  // 1: the spec leaves this pixel's value undefined

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba8(static_cast<std::size_t>(w) * h * 4, 0) {}

  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
  std::uint8_t* pixel(int x, int y) { return &rgba8[index(x, y) * 4]; }
  const std::uint8_t* pixel(int x, int y) const { return &rgba8[index(x, y) * 4]; }
  bool has_edge_mask() const { return !edge_mask.empty(); }
  bool has_undefined_mask() const { return !undefined_mask.empty(); }
};

}  // namespace glc
