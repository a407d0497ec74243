// The viewer's session without a window: it renders the case on the chosen backend, keeps the
// last good image over a bad edit, and shows the difference against the reference on D.
#include "harness/view/view_session.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <catch2/catch.hpp>

namespace glc {
namespace {

namespace fs = std::filesystem;

const char* const kQuad =
    "size: [8, 8]\nclear: [0, 0, 1, 1]\n"
    "draws:\n  - primitive: quads\n    color: [1, 0, 0, 1]\n    vertices:\n"
    "      - {position: [-1, -1, 0]}\n      - {position: [1, -1, 0]}\n"
    "      - {position: [1, 1, 0]}\n      - {position: [-1, 1, 0]}\n";

TEST_CASE("a view session renders the case and keeps the last good image over a bad edit") {
  const fs::path dir = fs::path(GLC_BINARY_DIR) / "test-output" / "view_session_test";
  fs::create_directories(dir);
  const fs::path path = dir / "quad.yaml";
  std::ofstream(path) << kQuad;
  std::FILE* log = std::tmpfile();
  ViewSession session(path.string(), "reference", log);
  REQUIRE(session.update());
  REQUIRE(session.shown().width == 8);
  const std::uint8_t* p = session.shown().pixel(4, 4);
  CHECK(std::vector<int>(p, p + 4) == std::vector<int>{255, 0, 0, 255});
  CHECK(session.title().find("reference") != std::string::npos);

  // A bad edit, with a later modification time: the log says why, the image stays.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::ofstream(path) << "size: [8, 8]\ndraws: []\n";
  fs::last_write_time(path, fs::last_write_time(path) + std::chrono::seconds(1));
  session.poll_file();
  session.update();
  CHECK(session.shown().pixel(4, 4)[0] == 255);
  std::rewind(log);
  std::string logged(4096, '\0');
  logged.resize(std::fread(logged.data(), 1, logged.size(), log));
  CHECK(logged.find("quad.yaml:2:8: ") != std::string::npos);  // the loader's FILE:LINE:COL

  // The reference against itself: no difference anywhere.
  session.toggle_diff();
  session.update();
  CHECK(session.shown().width == 8);
  std::fclose(log);
}

}  // namespace
}  // namespace glc
