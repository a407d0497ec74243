#include "harness/image/png_io.h"

#include <OpenImageIO/imageio.h>
#include <unistd.h>
#include <catch2/catch.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "harness/image/file_limit_test.h"

namespace {

std::string temp_path(const char* name) {
  // Per process: ctest runs test cases in parallel processes.
  return (std::filesystem::temp_directory_path() / (std::to_string(getpid()) + "." + name))
      .string();
}

}  // namespace

TEST_CASE("PNG round trip keeps every byte, alpha unassociated", "[png]") {
  glc::Image image(5, 3);
  for (std::size_t i = 0; i < image.rgba8.size(); ++i)
    image.rgba8[i] = static_cast<std::uint8_t>((i * 37 + 11) % 256);
  image.pixel(1, 1)[3] = 0;  // colour under zero alpha must survive (no premultiplication)
  image.pixel(1, 1)[0] = 200;
  const std::string path = temp_path("glc_png_roundtrip.png");
  glc::write_png(path, image);
  const glc::Image back = glc::read_png(path);
  REQUIRE(back.width == 5);
  REQUIRE(back.height == 3);
  CHECK(back.rgba8 == image.rgba8);
}

TEST_CASE("PNG files are top row first; Image is GL order (y up)", "[png]") {
  glc::Image image(1, 2);
  image.pixel(0, 0)[3] = image.pixel(0, 1)[3] = 255;  // opaque: no alpha handling involved
  image.pixel(0, 0)[0] = 10;                          // bottom row in GL
  image.pixel(0, 1)[0] = 250;                         // top row in GL
  const std::string path = temp_path("glc_png_order.png");
  glc::write_png(path, image);
  auto in = OIIO::ImageInput::open(path);
  REQUIRE(in);
  std::uint8_t rows[8];
  REQUIRE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, rows));
  CHECK(int(rows[0]) == 250);  // the file's first row is GL's top row
  CHECK(int(rows[4]) == 10);
}

TEST_CASE("Reading a missing PNG throws with the path", "[png]") {
  REQUIRE_THROWS_WITH(glc::read_png("/nonexistent/none.png"),
                      Catch::Matchers::Contains("/nonexistent/none.png"));
}

TEST_CASE("A failed write leaves no file behind", "[png]") {
  glc::Image empty;
  const std::string path = temp_path("glc_png_never.png");
  std::filesystem::remove(path);
  REQUIRE_THROWS(glc::write_png(path, empty));
  CHECK_FALSE(std::filesystem::exists(path));
}

TEST_CASE("A PNG the disk cannot hold leaves the old file whole and no temporary", "[png]") {
  // Noise does not compress: far more than the 512 bytes the child may write to a file.
  glc::Image noise(64, 64);
  for (std::size_t i = 0; i < noise.rgba8.size(); ++i)
    noise.rgba8[i] = static_cast<std::uint8_t>((i * 2654435761u) >> 13);
  const std::filesystem::path dir = temp_path("glc_png_full");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "golden.png").string();
  glc::Image old(2, 2);
  glc::write_png(path, old);
  const auto old_size = std::filesystem::file_size(path);
  const std::string error =
      glc::test::error_with_file_limit(512, [&] { glc::write_png(path, noise); });
  CHECK_THAT(error, Catch::Matchers::Contains(path + ": not written: ") &&
                        Catch::Matchers::Contains(std::strerror(EFBIG)));
  CHECK(std::filesystem::file_size(path) == old_size);
  CHECK(glc::read_png(path).rgba8 == old.rgba8);
  CHECK(std::distance(std::filesystem::directory_iterator(dir), {}) == 1);
  std::filesystem::remove_all(dir);
}
