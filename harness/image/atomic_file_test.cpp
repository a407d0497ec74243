#include "harness/image/atomic_file.h"

#include <unistd.h>
#include <catch2/catch.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "harness/image/file_limit_test.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

// Per process: ctest runs test cases in parallel processes.
fs::path fresh_dir(const char* name) {
  const fs::path dir = fs::temp_directory_path() / (std::to_string(::getpid()) + "." + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t entries(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::recursive_directory_iterator(dir)) ++n;
  return n;
}

TEST_CASE("a file written atomically has every byte, its folders made, and no temporary left") {
  const fs::path dir = fresh_dir("glc_atomic_whole");
  const std::string content(100000, 'x');
  write_file_atomically((dir / "a/b/file.txt").string(), content);
  write_file_atomically((dir / "a/b/file.txt").string(), content + "y");  // replaces it
  CHECK(read_all(dir / "a/b/file.txt") == content + "y");
  CHECK(entries(dir) == 3);  // a, a/b and the file
  fs::remove_all(dir);
}

TEST_CASE("a write the disk refuses leaves the old file and no temporary, and says why") {
  const fs::path dir = fresh_dir("glc_atomic_full");
  const fs::path path = dir / "report.html";
  write_file_atomically(path.string(), "old report");
  // 9000 bytes into a file that may hold 4096: the first write is short, the next fails.
  const std::string error = test::error_with_file_limit(
      4096, [&] { write_file_atomically(path.string(), std::string(9000, 'n')); });
  CHECK_THAT(error, Catch::Contains(path.string() +
                                    ": not written: write failed after 4096 of "
                                    "9000 bytes: " +
                                    std::strerror(EFBIG)));
  CHECK(read_all(path) == "old report");
  CHECK(entries(dir) == 1);
  fs::remove_all(dir);
}

TEST_CASE("a file whose folder cannot be made names the file, the folder and the OS error") {
  const fs::path dir = fresh_dir("glc_atomic_nodir");
  write_file_atomically((dir / "plain").string(), "a file, not a folder");
  REQUIRE_THROWS_WITH(
      write_file_atomically((dir / "plain/x.json").string(), "{}"),
      Catch::Contains((dir / "plain/x.json").string() + ": not written: cannot create directory " +
                      (dir / "plain").string() + ": "));
  CHECK(entries(dir) == 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace glc
