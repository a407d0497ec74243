#include "harness/image/png_io.h"

#include <OpenImageIO/imageio.h>

#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace glc {
namespace {

namespace fs = std::filesystem;

std::string temporary_beside(const std::string& path) {
  // Same directory, so the final rename is atomic; pid-tagged so parallel writers never share.
  const fs::path p(path);
  return (p.parent_path() /
          ("." + p.filename().string() + "." + std::to_string(::getpid()) + ".tmp.png"))
      .string();
}

// Writes `channels`-channel 8-bit rows given bottom row first (GL order) as a PNG, top row first.
void write_rows(const std::string& path, int width, int height, int channels,
                const std::uint8_t* gl_order_pixels) {
  const std::string tmp = temporary_beside(path);
  auto out = OIIO::ImageOutput::create(tmp);
  if (!out) throw std::runtime_error(path + ": cannot write PNG: " + OIIO::geterror());
  OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:UnassociatedAlpha", 1);
  if (!out->open(tmp, spec)) throw std::runtime_error(path + ": " + out->geterror());
  // A negative y stride starting at the top GL row writes rows top first without a copy.
  const auto row = static_cast<OIIO::stride_t>(width) * channels;
  const std::uint8_t* top_row = gl_order_pixels + static_cast<std::size_t>(height - 1) * row;
  const bool ok = out->write_image(OIIO::TypeDesc::UINT8, top_row, OIIO::AutoStride, -row);
  const std::string err = ok ? std::string() : out->geterror();
  out->close();
  if (!ok) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": " + err);
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename into place: " + ec.message());
  }
}

}  // namespace

void write_png(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba8.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    throw std::runtime_error(path + ": image has no pixels or inconsistent size");
  write_rows(path, image.width, image.height, 4, image.rgba8.data());
}

void write_mask_png(const std::string& path, int width, int height,
                    const std::vector<std::uint8_t>& mask) {
  if (width <= 0 || height <= 0 || mask.size() != static_cast<std::size_t>(width) * height)
    throw std::runtime_error(path + ": mask has no pixels or inconsistent size");
  std::vector<std::uint8_t> grey(mask.size());
  for (std::size_t i = 0; i < mask.size(); ++i) grey[i] = mask[i] ? 255 : 0;
  write_rows(path, width, height, 1, grey.data());
}

Image read_png(const std::string& path) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) throw std::runtime_error(path + ": cannot read image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  const int w = spec.width, h = spec.height, c = spec.nchannels;
  if (w <= 0 || h <= 0 || c < 1 || c > 4)
    throw std::runtime_error(path + ": unsupported image layout");
  std::vector<std::uint8_t> file_rows(static_cast<std::size_t>(w) * h * c);
  if (!in->read_image(0, 0, 0, c, OIIO::TypeDesc::UINT8, file_rows.data()))
    throw std::runtime_error(path + ": " + in->geterror());
  in->close();
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* src = &file_rows[static_cast<std::size_t>(h - 1 - y) * w * c];
    for (int x = 0; x < w; ++x, src += c) {
      std::uint8_t* dst = image.pixel(x, y);
      const bool grey = c <= 2;
      dst[0] = src[0];
      dst[1] = grey ? src[0] : src[1];
      dst[2] = grey ? src[0] : src[2];
      dst[3] = c == 4 ? src[3] : c == 2 ? src[1] : 255;
    }
  }
  return image;
}

}  // namespace glc
