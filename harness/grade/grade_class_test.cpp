// The submissions found in SUBMISSIONS: one per folder, and a link loop is that student's
// result rather than an exception that stops the class.
#include "harness/grade/grade_class.h"

#include <unistd.h>

#include <stdexcept>

#include <catch2/catch.hpp>

namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("glc_grade_class." + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST_CASE("a symbolic link loop among the submissions is a student whose folder cannot be read") {
  const fs::path dir = fresh_dir("loops");
  fs::create_directories(dir / "alice");
  fs::create_directories(dir / ".git");
  fs::create_symlink("loop", dir / "loop");
  fs::create_symlink("b", dir / "a");
  fs::create_symlink("a", dir / "b");
  fs::create_symlink("/nonexistent", dir / "dangling");
  const std::vector<glc::Submission> found = glc::find_submissions(dir.string(), "");
  REQUIRE(found.size() == 4);
  CHECK(found[0].student == "a");
  CHECK(found[0].unreadable == (dir / "a").string() + ": symbolic link loop, expected a folder");
  CHECK(found[1].student == "alice");
  CHECK(found[1].unreadable.empty());
  CHECK(found[2].student == "b");
  CHECK(found[3].student == "loop");
  CHECK(found[3].unreadable == (dir / "loop").string() + ": symbolic link loop, expected a folder");
}

TEST_CASE("a submissions folder that is a symbolic link loop is bad input naming it") {
  const fs::path dir = fresh_dir("self");
  fs::create_symlink("self", dir / "self");
  const std::string path = (dir / "self").string();
  CHECK_THROWS_AS(glc::find_submissions(path, ""), std::invalid_argument);
  CHECK_THROWS_WITH(glc::find_submissions(path, ""),
                    path + ": symbolic link loop, expected a readable folder of submissions");
}
