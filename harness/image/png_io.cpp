#include "harness/image/png_io.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <stdexcept>
#include <string_view>

#include "harness/image/atomic_file.h"

namespace glc {
namespace {

// Encodes `channels`-channel 8-bit rows given bottom row first (GL order) as a PNG in memory,
// top row first, then writes it through write_file_atomically, which checks every byte of it
// onto the disk (OpenImageIO's own file output does not report a failed flush at close).
void write_rows(const std::string& path, int width, int height, int channels,
                const std::uint8_t* gl_order_pixels) {
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput memory(bytes);
  auto out = OIIO::ImageOutput::create("png");
  if (!out) throw std::runtime_error(path + ": not written: no PNG writer: " + OIIO::geterror());
  OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:UnassociatedAlpha", 1);
  if (!out->set_ioproxy(&memory) || !out->open(path, spec))
    throw std::runtime_error(path + ": not written: cannot encode PNG: " + out->geterror());
  // A negative y stride starting at the top GL row writes rows top first without a copy.
  const auto row = static_cast<OIIO::stride_t>(width) * channels;
  const std::uint8_t* top_row = gl_order_pixels + static_cast<std::size_t>(height - 1) * row;
  const bool written = out->write_image(OIIO::TypeDesc::UINT8, top_row, OIIO::AutoStride, -row);
  const bool closed = out->close();
  if (!written || !closed)
    throw std::runtime_error(path + ": not written: cannot encode PNG: " + out->geterror());
  write_file_atomically(
      path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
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
