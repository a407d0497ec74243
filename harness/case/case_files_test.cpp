// Case discovery: every .yaml under the paths, and a symbolic link loop where a case would be is
// bad input naming the path, not an uncaught filesystem_error.
#include "harness/case/case_files.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <catch2/catch.hpp>

namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("glc_case_files." + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir / "cases/sub");
  std::ofstream(dir / "cases/a.yaml") << "size: [1, 1]\n";
  std::ofstream(dir / "cases/sub/b.yaml") << "size: [1, 1]\n";
  std::ofstream(dir / "cases/notes.txt") << "not a case\n";
  return dir;
}

std::string loop_message(const fs::path& path) {
  return path.string() + ": symbolic link loop, expected a case file or folder";
}

}  // namespace

TEST_CASE("case discovery finds every .yaml file under a folder, sorted") {
  const fs::path dir = fresh_dir("plain");
  fs::create_symlink("/nonexistent.yaml", dir / "cases/dangling.yaml");
  fs::create_directory_symlink("sub", dir / "cases/linked");  // links to folders are not followed
  fs::create_symlink("loop", dir / "cases/loop");             // not named as a case
  CHECK(glc::discover_case_files({(dir / "cases").string()}) ==
        std::vector<std::string>{(dir / "cases/a.yaml").string(),
                                 (dir / "cases/sub/b.yaml").string()});
}

TEST_CASE("a .yaml symbolic link loop in a cases folder is bad input naming it") {
  const fs::path dir = fresh_dir("self_loop");
  fs::create_symlink("loop.yaml", dir / "cases/sub/loop.yaml");
  CHECK_THROWS_AS(glc::discover_case_files({(dir / "cases").string()}), std::invalid_argument);
  CHECK_THROWS_WITH(glc::discover_case_files({(dir / "cases").string()}),
                    loop_message(dir / "cases/sub/loop.yaml"));
}

TEST_CASE("a two-link cycle of .yaml files is bad input naming the first link met") {
  const fs::path dir = fresh_dir("cycle");
  fs::create_symlink("b.yaml", dir / "cases/sub/a.yaml");
  fs::remove(dir / "cases/sub/b.yaml");
  fs::create_symlink("a.yaml", dir / "cases/sub/b.yaml");
  try {
    glc::discover_case_files({(dir / "cases").string()});
    FAIL("no exception for the cycle");
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    CHECK((message == loop_message(dir / "cases/sub/a.yaml") ||
           message == loop_message(dir / "cases/sub/b.yaml")));
  }
}

TEST_CASE("a named path that is a symbolic link loop is bad input naming it") {
  const fs::path dir = fresh_dir("named");
  fs::create_symlink("loop", dir / "loop");
  CHECK_THROWS_WITH(glc::discover_case_files({(dir / "loop").string()}),
                    loop_message(dir / "loop"));
  CHECK_THROWS_WITH(glc::discover_case_files({(dir / "absent").string()}),
                    (dir / "absent").string() + ": no such case file or folder");
}
