#include <unistd.h>
#include <yaml-cpp/yaml.h>
#include <catch2/catch.hpp>
#include <csignal>

#include "tests/run_helpers.h"

namespace glc::test {
namespace {

// Compares the reference with its own float variant: no GL needed, passes within 1 LSB.
const std::string kFloatCompare =
    "expect:\n  compare:\n    - {expected: reference, actual: reference-float}\n";

std::string run_args(const fs::path& dir, const std::string& more = "") {
  return "run '" + (dir / "cases").string() + "' --cases-root '" + (dir / "cases").string() +
         "' --out '" + (dir / "out").string() + "' --junit '" + (dir / "out/junit.xml").string() +
         "' " + more;
}

TEST_CASE("run: a passing suite exits 0 and writes results.json and report.html and JUnit") {
  const fs::path dir = fresh_dir("run_pass");
  write_text(dir / "cases/demo/a.yaml", sphere_case(kFloatCompare));
  write_text(dir / "cases/demo/b.yaml", sphere_case(kFloatCompare));
  const CommandResult r = run_glconform(run_args(dir));
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("reference vs reference-float"));
  CHECK_THAT(r.output, Catch::Contains("report: "));
  const YAML::Node json = YAML::LoadFile((dir / "out/results.json").string());
  CHECK(json["complete"].as<bool>());
  REQUIRE(json["results"].size() == 2);
  CHECK(json["results"][0]["case"].as<std::string>() == "demo/a");
  CHECK(json["results"][0]["status"].as<std::string>() == "pass");
  CHECK(json["results"][0]["stats"]["compared"].as<long>() > 0);
  const std::string heatmap = json["results"][0]["heatmap"].as<std::string>();
  CHECK(fs::exists(dir / "out" / heatmap));
  const std::string junit = read_text(dir / "out/junit.xml");
  CHECK_THAT(junit, Catch::Contains("<testcase classname=\"demo\" name=\"demo/a: reference vs "
                                    "reference-float\""));
  CHECK(fs::exists(dir / "out/report.html"));
}

TEST_CASE("run: a failing known deviation is expected-fail and a passing one fails the run") {
  const fs::path dir = fresh_dir("run_deviation");
  // Phong and Gouraud disagree on a highlight by design: a recorded deviation, failing as told.
  write_text(dir / "cases/demo/xfail.yaml",
             sphere_case("expect:\n  compare:\n    - {expected: reference, actual: "
                         "reference-phong, threshold: 0, edge: 0}\n  known_deviations:\n    - "
                         "backend: reference-phong\n      reason: per-fragment lighting\n      "
                         "evidence: spec 2.14.1 lights vertices\n"));
  const CommandResult xfail = run_glconform(run_args(dir));
  INFO(xfail.output);
  CHECK(xfail.exit_code == 0);
  CHECK_THAT(read_text(dir / "out/results.json"), Catch::Contains("\"status\": \"expected-fail\""));
  write_text(dir / "cases/demo/xpass.yaml",
             sphere_case(kFloatCompare +
                         "  known_deviations:\n    - backend: reference-float\n      reason: "
                         "stale\n      evidence: none\n"));
  const CommandResult xpass = run_glconform(run_args(dir));
  INFO(xpass.output);
  CHECK(xpass.exit_code == 1);
  CHECK_THAT(xpass.output, Catch::Contains("unexpected-pass: demo/xpass"));
}

TEST_CASE("run: a case that does not load exits 2 before anything is written") {
  const fs::path dir = fresh_dir("run_bad");
  write_text(dir / "cases/demo/good.yaml", sphere_case(kFloatCompare));
  write_text(dir / "cases/demo/zbad.yaml",
             "lights:\n  - index: 0\n    spot_cutoff: 120\n    position: [0, 0, 1, 1]\n");
  const CommandResult r = run_glconform(run_args(dir));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains("zbad.yaml:3:"));
  CHECK_THAT(r.output, Catch::Contains("GL_INVALID_VALUE"));
  CHECK_FALSE(fs::exists(dir / "out"));
}

TEST_CASE("run: bad options exit 2 with the usage") {
  const fs::path dir = fresh_dir("run_options");
  write_text(dir / "cases/demo/a.yaml", sphere_case(kFloatCompare));
  for (const char* bad : {"--shard 3/2", "--shard x", "-j 0", "--backends nosuch", "--filter '('",
                          "--frobnicate 1"}) {
    const CommandResult r = run_glconform(run_args(dir, bad));
    INFO(bad << "\n" << r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("usage: glconform run"));
  }
}

// Starts a run of several Mesa-backed cases, kills it after the first case is reported, and
// reads what it left.
TEST_CASE("run: an interrupted run leaves a valid partial report") {
  const fs::path dir = fresh_dir("run_interrupted");
  for (int i = 0; i < 6; ++i)
    write_text(dir / ("cases/demo/c" + std::to_string(i) + ".yaml"), sphere_case());
  int out[2];
  REQUIRE(::pipe(out) == 0);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::dup2(out[1], 2);
    ::close(out[0]);
    const std::string cases = (dir / "cases").string(), report = (dir / "out").string();
    ::execl(GLC_PROGRAM, GLC_PROGRAM, "run", cases.c_str(), "--cases-root", cases.c_str(), "--out",
            report.c_str(), "--backends", "osmesa,glsl-phong", "-j", "1", nullptr);
    ::_exit(127);
  }
  ::close(out[1]);
  std::string seen;
  char c;
  while (seen.find("[1/6]") == std::string::npos && ::read(out[0], &c, 1) == 1) seen += c;
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ::close(out[0]);
  INFO(seen);
  REQUIRE(seen.find("[1/6]") != std::string::npos);
  const YAML::Node json = YAML::LoadFile((dir / "out/results.json").string());
  const int done = json["cases_done"].as<int>();
  CHECK(json["cases_total"].as<int>() == 6);
  CHECK(done >= 1);
  if (done == 6) {
    WARN("the run finished before it could be interrupted; partial state not observed");
    return;
  }
  CHECK_FALSE(json["complete"].as<bool>());
  // Per case: the two comparisons, and the built-in state probe that glsl-phong brings.
  CHECK(json["results"].size() == static_cast<std::size_t>(3 * done));
  CHECK_THAT(read_text(dir / "out/report.html"), Catch::Contains("INCOMPLETE"));
}

TEST_CASE("run: an empty shard passes but an empty selection is bad input") {
  const fs::path dir = fresh_dir("run_empty");
  write_text(dir / "cases/demo/a.yaml", sphere_case(kFloatCompare));
  const CommandResult shard = run_glconform(run_args(dir, "--filter nothing --shard 2/2"));
  CHECK(shard.exit_code == 0);
  CHECK(fs::exists(dir / "out/results.json"));
  const CommandResult none = run_glconform(run_args(dir, "--filter nothing"));
  CHECK(none.exit_code == 2);
  CHECK_THAT(none.output, Catch::Contains("no case selected"));
}

}  // namespace
}  // namespace glc::test
