// The fuzzing corpus (tests/fuzz_corpus/, grown by tools/fuzz) replayed through load_case() in
// the ordinary build, no libFuzzer needed: every input, each of them bytes the loader once
// struggled with or a path it had not taken, loads or is refused with a located CaseError, as
// harness/case/fuzz/load_case_fuzz.cpp demands (docs/fuzzing-and-sanitizers.md).
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "harness/backends/catalog.h"
#include "harness/case/load_case.h"

namespace fs = std::filesystem;

TEST_CASE("every fuzzing corpus input loads or is refused with a located CaseError") {
  std::vector<fs::path> inputs;
  for (const fs::directory_entry& entry :
       fs::directory_iterator(fs::path(GLC_SOURCE_DIR) / "tests/fuzz_corpus"))
    if (entry.is_regular_file()) inputs.push_back(entry.path());
  std::sort(inputs.begin(), inputs.end());
  REQUIRE_FALSE(inputs.empty());
  for (const fs::path& input : inputs) {
    INFO(input.string());
    try {
      glc::load_case(input.string(), "cases", glc::backend_vocabulary());
    } catch (const glc::CaseError& e) {
      CHECK(e.line >= 1);
      CHECK(e.column >= 1);
    } catch (const std::exception& e) {
      FAIL_CHECK("an exception other than CaseError: " << e.what());
    }
  }
}
