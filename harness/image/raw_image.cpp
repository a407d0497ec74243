#include "harness/image/raw_image.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace glc {
namespace {

constexpr int kMaxSide = 16384;  // larger than any size a case may ask for (8192)

}  // namespace

bool is_raw_image_path(const std::string& path) {
  return path.size() > 5 && path.compare(path.size() - 5, 5, ".rgba") == 0;
}

void write_raw_image(const std::string& path, const Image& image) {
  if (image.rgba8.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    throw std::runtime_error(path + ": image has an inconsistent size");
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << "GLCRGBA8 " << image.width << ' ' << image.height << '\n';
  out.write(reinterpret_cast<const char*>(image.rgba8.data()),
            static_cast<std::streamsize>(image.rgba8.size()));
  if (!out) throw std::runtime_error(path + ": cannot write the image");
}

Image read_raw_image(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the image");
  std::string magic;
  int width = 0, height = 0;
  in >> magic >> width >> height;
  if (magic != "GLCRGBA8" || width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide ||
      in.get() != '\n')
    throw std::runtime_error(path + ": not a GLCRGBA8 image");
  Image image(width, height);
  in.read(reinterpret_cast<char*>(image.rgba8.data()),
          static_cast<std::streamsize>(image.rgba8.size()));
  if (in.gcount() != static_cast<std::streamsize>(image.rgba8.size()))
    throw std::runtime_error(path + ": the image is truncated");
  return image;
}

}  // namespace glc
