// A shader is looked up in the student's folder without leaving it: links inside are followed,
// links out (to another student's folder too) are refused, a loop is a message.
#include "harness/grade/submission_files.h"

#include <unistd.h>

#include <fstream>

#include <catch2/catch.hpp>

namespace {

namespace fs = std::filesystem;
using Problem = glc::SubmissionFile::Problem;

// TMP/glc_submission_files.PID/NAME, emptied.
fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("glc_submission_files." + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& path) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << "void main() {}\n";
}

}  // namespace

TEST_CASE("a file inside the folder, or a link that stays inside, may be read") {
  const fs::path dir = fresh_dir("inside");
  write(dir / "al/phong.vert");
  write(dir / "al/src/lit.frag");
  fs::create_symlink("src/lit.frag", dir / "al/phong.frag");
  fs::create_directory_symlink("src", dir / "al/shaders");
  CHECK(glc::check_submission_file(dir / "al", "phong.vert").problem == Problem::none);
  CHECK(glc::check_submission_file(dir / "al", "phong.frag").problem == Problem::none);
  CHECK(glc::check_submission_file(dir / "al", "shaders/lit.frag").problem == Problem::none);
}

TEST_CASE("a link out of the folder is refused, another student's folder included") {
  const fs::path dir = fresh_dir("outside");
  write(dir / "secret.txt");
  write(dir / "alice/phong.frag");  // "al" is a prefix of "alice" as a string, not as a folder
  fs::create_directories(dir / "al");
  fs::create_symlink(dir / "secret.txt", dir / "al/phong.vert");
  fs::create_symlink("../alice/phong.frag", dir / "al/phong.frag");
  fs::create_directory_symlink("..", dir / "al/up");
  const std::string refused =
      ": symbolic link out of the submission folder, expected a file "
      "inside it";
  for (const std::string name : {"phong.vert", "phong.frag", "up/secret.txt"}) {
    INFO(name);
    const glc::SubmissionFile f = glc::check_submission_file(dir / "al", name);
    CHECK(f.problem == Problem::refused);
    CHECK(f.message == name + refused);
  }
}

TEST_CASE("a symbolic link loop is a message, not an exception") {
  const fs::path dir = fresh_dir("loop");
  fs::create_directories(dir / "s");
  fs::create_symlink("phong.vert", dir / "s/phong.vert");
  fs::create_symlink("a", dir / "s/phong.frag");
  fs::create_symlink("b", dir / "s/a");
  fs::create_symlink("a", dir / "s/b");
  for (const std::string name : {"phong.vert", "phong.frag"}) {
    const glc::SubmissionFile f = glc::check_submission_file(dir / "s", name);
    CHECK(f.problem == Problem::refused);
    CHECK(f.message == name + ": symbolic link loop, expected a file");
  }
  fs::create_symlink("loop", dir / "loop");
  const glc::SubmissionFile f = glc::check_submission_file(dir / "loop", "phong.vert");
  CHECK(f.problem == Problem::refused);
  CHECK(f.message == (dir / "loop").string() + ": symbolic link loop, expected a folder");
}

TEST_CASE("nothing there, a link to nothing, or a folder in the shader's place is missing") {
  const fs::path dir = fresh_dir("missing");
  fs::create_directories(dir / "s/phong.frag");
  fs::create_symlink("/nonexistent/phong.vert", dir / "s/linked.vert");
  for (const std::string name : {"phong.vert", "linked.vert", "phong.frag", "phong.frag/x"})
    CHECK(glc::check_submission_file(dir / "s", name).problem == Problem::missing);
}

TEST_CASE("a path is inside a folder when the folder's components all lead it") {
  CHECK(glc::path_is_inside("/a/b", "/a/b/c"));
  CHECK(glc::path_is_inside("/a/b", "/a/b/c/d"));
  CHECK(glc::path_is_inside("/", "/etc"));
  CHECK(!glc::path_is_inside("/a/b", "/a/bc"));
  CHECK(!glc::path_is_inside("/a/b", "/a/b"));
  CHECK(!glc::path_is_inside("/a/b", "/a"));
  CHECK(!glc::path_is_inside("/a/b", "/etc/shadow"));
}

TEST_CASE("a near miss is a file differing in letter case or by one letter, never the file") {
  const fs::path dir = fresh_dir("near_miss");
  write(dir / "a/Phong.frag");
  write(dir / "b/phong.frg");
  write(dir / "c/phong.frag.txt");
  write(dir / "d/sub/phong.vert");
  write(dir / "e/phonk.frag");
  CHECK(glc::near_miss(dir / "a", "phong.frag") == "Phong.frag");
  CHECK(glc::near_miss(dir / "b", "phong.frag") == "phong.frg");
  CHECK(glc::near_miss(dir / "c", "phong.frag").empty());  // four letters more
  CHECK(glc::near_miss(dir / "d", "sub/phong.frag").empty());
  CHECK(glc::near_miss(dir / "d", "sub/phong.vrt") == "sub/phong.vert");
  CHECK(glc::near_miss(dir / "e", "phong.frag") == "phonk.frag");
  CHECK(glc::near_miss(dir / "nowhere", "phong.frag").empty());
}
