// The bad-input corpus (tests/bad_cases/) through load_case() directly: every file is rejected
// with exactly the first line its .expected file holds. tests/bad_cases_test.cpp runs the same
// corpus through the glconform program (exit code, nothing written).
#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "harness/backends/catalog.h"
#include "harness/case/load_case.h"

namespace fs = std::filesystem;

TEST_CASE("every bad case is rejected with its expected FILE:LINE:COL: message") {
  fs::current_path(GLC_SOURCE_DIR);  // paths in messages are relative to the repository root
  int checked = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator("tests/bad_cases")) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string path = "tests/bad_cases/" + entry.path().filename().string();
    std::string expected;
    std::getline(std::ifstream(path + ".expected"), expected);
    INFO(path);
    REQUIRE_FALSE(expected.empty());
    try {
      glc::load_case(path, "cases", glc::backend_vocabulary());
      FAIL("loaded without an error");
    } catch (const glc::CaseError& e) {
      CHECK(e.what() == expected);
      CHECK(e.line >= 1);
      CHECK(e.column >= 1);
    }
    ++checked;
  }
  CHECK(checked >= 200);
}
