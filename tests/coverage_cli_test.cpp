// `glconform coverage`: the table on stdout, coverage.md and coverage.json under --out, exit 1
// while a row is not reached and 0 when every row is, bad input refused with exit 2 and nothing
// written; and the suite itself reaches every row (docs/coverage.md).
#include <string>

#include <catch2/catch.hpp>

#include "tests/run_helpers.h"

namespace glc::test {
namespace {

// Light 1 with an ambient of its own: GL_LIGHT1 ambient is reached, GL_LIGHT2 ambient is not.
const char* kOneLightCase =
    "description: One light with an ambient colour.\n"
    "lights:\n  - index: 1\n    ambient: [0.2, 0.1, 0, 1]\n"
    "enable: [lighting]\n"
    "draws:\n  - mesh: {grid: {n: 1}}\n";

std::string line_with(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  if (at == std::string::npos) return "";
  const std::size_t start = text.rfind('\n', at) + 1;
  return text.substr(start, text.find('\n', at) - start);
}

TEST_CASE("coverage lists the cases that reach each row and flags the rest with exit 1") {
  const fs::path dir = fresh_dir("coverage-one");
  write_text(dir / "cases" / "one_light.yaml", kOneLightCase);
  const CommandResult r =
      run_glconform("coverage " + (dir / "cases").string() + " --out " + (dir / "out").string() +
                    " --cases-root " + (dir / "cases").string());
  INFO(r.output);
  CHECK(r.exit_code == 1);
  CHECK(line_with(r.output, "GL_LIGHT1 ambient").find("one_light") != std::string::npos);
  CHECK(line_with(r.output, "GL_LIGHT2 ambient").find("NOT REACHED") != std::string::npos);
  // Light 1's diffuse is its default (0, 0, 0, 1): not exercised.
  CHECK(line_with(r.output, "GL_LIGHT1 diffuse").find("NOT REACHED") != std::string::npos);
  CHECK(line_with(r.output, "light1").find("one_light") != std::string::npos);
  CHECK(r.output.find("not reached (in 1 cases)") != std::string::npos);
  const std::string json = read_text(dir / "out" / "coverage.json");
  CHECK(json.find("\"id\": \"light.1.ambient\",\n      \"group\": \"glLight\",\n      \"label\": "
                  "\"GL_LIGHT1 ambient\",\n      \"spec\": \"2.14.1 table 2.10\",\n      "
                  "\"reached\": true") != std::string::npos);
  CHECK(json.find("\"cases\": 1") != std::string::npos);
  const std::string md = read_text(dir / "out" / "coverage.md");
  CHECK(md.find("## glLight") != std::string::npos);
  CHECK(md.find("| GL_LIGHT2 ambient | 2.14.1 table 2.10 | 0 | **NOT REACHED** |") !=
        std::string::npos);
}

TEST_CASE("the suite's cases reach every row of the coverage table") {
  const std::string cases = std::string(GLC_SOURCE_DIR) + "/cases";
  const CommandResult r = run_glconform("coverage " + cases + " --cases-root " + cases);
  INFO(r.output);
  CHECK(r.output.find("NOT REACHED") == std::string::npos);
  CHECK(r.exit_code == 0);
}

TEST_CASE("coverage refuses bad input with exit 2 and writes nothing") {
  const fs::path dir = fresh_dir("coverage-bad");
  write_text(dir / "cases" / "bad.yaml", "draws:\n  - mesh: {grid: {n: 0}}\n");
  const CommandResult bad_case =
      run_glconform("coverage " + (dir / "cases").string() + " --out " + (dir / "out").string());
  INFO(bad_case.output);
  CHECK(bad_case.exit_code == 2);
  CHECK(bad_case.output.find("bad.yaml:2:") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "out"));
  const CommandResult bad_option = run_glconform("coverage --frobnicate");
  CHECK(bad_option.exit_code == 2);
  CHECK(bad_option.output.find("usage: glconform coverage") != std::string::npos);
  const CommandResult missing = run_glconform("coverage " + (dir / "nothing").string());
  CHECK(missing.exit_code == 2);
}

}  // namespace
}  // namespace glc::test
