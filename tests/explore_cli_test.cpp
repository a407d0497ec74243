// `glconform explore` end to end: a fixed seed and a few scenes on the real backends, the
// report and the findings it writes, and bad options refused before anything runs.
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>

#include "tests/run_helpers.h"

using glc::test::fresh_dir;
using glc::test::read_text;
using glc::test::run_glconform;

namespace {

namespace fs = std::filesystem;

}  // namespace

TEST_CASE("explore runs a fixed seed for a few scenes and writes its report") {
  const fs::path dir = fresh_dir("explore-cli");
  const glc::test::CommandResult r = run_glconform(
      "explore --seed 3 --scenes 3 --budget 5m --known none --minimize-tests 30 "
      "-j 2 --out '" +
      dir.string() + "'");
  INFO(r.output);
  // 0: no new finding; 1: a new finding (Mesa and the reference may disagree on a random
  // scene). Anything else is a failure of the command itself.
  CHECK((r.exit_code == 0 || r.exit_code == 1));
  CHECK(r.output.find("3 scenes") != std::string::npos);
  CHECK(r.output.find("0 scenes refused") != std::string::npos);
  const std::string report = read_text(dir / "report.md");
  CHECK(report.starts_with("# glconform explore\n"));
  CHECK(report.find("Seed 3") != std::string::npos);
  CHECK(fs::is_directory(dir / "findings"));
  // Every finding is a case the program loads and renders.
  for (const auto& entry : fs::directory_iterator(dir / "findings")) {
    if (entry.path().extension() != ".yaml") continue;
    INFO(entry.path());
    const std::string text = read_text(entry.path());
    CHECK(text.starts_with("# Found by glconform explore --seed 3"));
    CHECK(text.find("\n# Needs: ") != std::string::npos);
    const glc::test::CommandResult render =
        run_glconform("render '" + entry.path().string() + "' --backend reference -o '" +
                      (dir / "finding.png").string() + "'");
    CHECK(render.exit_code == 0);
  }
}

TEST_CASE("explore refuses bad options with exit 2 and a clear message") {
  const struct {
    const char* args;
    const char* message;
  } bad[] = {
      {"explore --budget 10x", "--budget must be a duration such as 90s, 10m or 1h"},
      {"explore --budget -5m", "--budget must be a duration"},
      {"explore --seed abc", "--seed must be a whole number"},
      {"explore -j 0", "-j"},
      {"explore --backends osmesa,nosuch", "unknown backend 'nosuch'"},
      {"explore --backends reference", "is not compared with a reference by default"},
      {"explore --frobnicate", "unknown option '--frobnicate'"},
      {"explore stray", "unexpected argument 'stray'"},
      {"explore --known /nonexistent/cases", "--known: '/nonexistent/cases' is not a folder"},
  };
  for (const auto& b : bad) {
    const fs::path dir = fresh_dir("explore-bad");
    const glc::test::CommandResult r =
        run_glconform(std::string(b.args) + " --out '" + (dir / "out").string() + "'");
    INFO(b.args << "\n" << r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("glconform explore: ") != std::string::npos);
    CHECK(r.output.find(b.message) != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "out"));
  }
}

TEST_CASE("explore --help describes the options and exit codes") {
  const glc::test::CommandResult r = run_glconform("explore --help");
  CHECK(r.exit_code == 0);
  CHECK(r.output.starts_with("usage: glconform explore"));
  CHECK(r.output.find("--budget T") != std::string::npos);
  CHECK(r.output.find("--seed S") != std::string::npos);
}
