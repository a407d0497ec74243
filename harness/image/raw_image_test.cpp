#include "harness/image/raw_image.h"

#include <unistd.h>
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

namespace {

std::string temp_path(const char* name) {
  // Per process: ctest runs test cases in parallel processes.
  return (std::filesystem::temp_directory_path() / (std::to_string(getpid()) + "." + name))
      .string();
}

}  // namespace

TEST_CASE("Raw worker images round-trip every byte", "[raw]") {
  glc::Image image(7, 3);
  for (std::size_t i = 0; i < image.rgba8.size(); ++i)
    image.rgba8[i] = static_cast<std::uint8_t>((i * 53 + 5) % 256);
  const std::string path = temp_path("glc_raw_roundtrip.rgba");
  glc::write_raw_image(path, image);
  const glc::Image back = glc::read_raw_image(path);
  CHECK(back.width == 7);
  CHECK(back.height == 3);
  CHECK(back.rgba8 == image.rgba8);
}

TEST_CASE("A truncated or foreign raw image is refused with its path", "[raw]") {
  const std::string path = temp_path("glc_raw_truncated.rgba");
  {
    std::ofstream out(path, std::ios::binary);
    out << "GLCRGBA8 4 4\n" << std::string(10, 'x');  // 64 bytes expected
  }
  REQUIRE_THROWS_WITH(glc::read_raw_image(path), Catch::Matchers::Contains("truncated"));
  {
    std::ofstream out(path, std::ios::binary);
    out << "\x89PNG\r\n";
  }
  REQUIRE_THROWS_WITH(glc::read_raw_image(path), Catch::Matchers::Contains(path));
  CHECK(glc::is_raw_image_path("a/b.rgba"));
  CHECK_FALSE(glc::is_raw_image_path("a/b.png"));
}
