// The built-in state probe end to end: `glconform run` reads every built-in uniform of a case
// at each draw in a worker and reports it as the record `spec vs builtin-state`
// (docs/builtin-state.md).
#include <yaml-cpp/yaml.h>
#include <catch2/catch.hpp>
#include <optional>

#include "tests/run_helpers.h"

namespace glc::test {
namespace {

std::optional<YAML::Node> probe_record(const YAML::Node& results) {
  for (const YAML::Node& r : results)
    if (r["actual"]["variant"].as<std::string>() == "builtin-state") return r;
  return std::nullopt;
}

// `glconform run` on DIR/cases, as the case root, into DIR/out.
CommandResult run_cases_of(const fs::path& dir) {
  return run_glconform("run '" + (dir / "cases").string() + "' --cases-root '" +
                       (dir / "cases").string() + "' --out '" + (dir / "out").string() + "'");
}

TEST_CASE("run: the built-in state probe reports the default light's half vector as known") {
  const fs::path dir = fresh_dir("builtin_state_known");
  const std::string cases = std::string(GLC_SOURCE_DIR) + "/cases";
  const CommandResult r = run_glconform(
      "run '" + cases + "/builtins/half_vector_default_light.yaml' --cases-root '" + cases +
      "' --backends glsl-phong-builtins --out '" + (dir / "out").string() + "'");
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("spec vs builtin-state"));
  const YAML::Node json = YAML::LoadFile((dir / "out/results.json").string());
  const std::optional<YAML::Node> found = probe_record(json["results"]);
  REQUIRE(found);
  const YAML::Node rec = *found;
  CHECK(rec["status"].as<std::string>() == "expected-fail");
  const YAML::Node b = rec["builtin_state"];
  CHECK(b["members"].as<int>() == 185);
  CHECK(b["draws"].as<int>() == 1);
  CHECK(b["mismatches"].size() == 0);
  CHECK(b["per_member"].size() == 185);
  // Light 0 keeps its default position: halfVector reads zero; every light has cutoff 180.
  std::string known;
  for (const YAML::Node& k : b["known"]) known += k.as<std::string>() + "\n";
  CHECK_THAT(known, Catch::Contains("gl_LightSource[0].halfVector at draw 0: got (0, 0, 0)"));
  CHECK_THAT(known, Catch::Contains("[known: mesa-half-vector-default-position]"));
  CHECK_THAT(known, Catch::Contains("gl_LightSource[7].spotCosCutoff at draw 0: got (0)"));
  CHECK(b["checked"].as<int>() == b["matched"].as<int>() + static_cast<int>(b["known"].size()));
}

TEST_CASE("run: a light moved off its default position has a matching half vector") {
  const fs::path dir = fresh_dir("builtin_state_moved");
  // Position (1, 0, 1, 0): h = (1, 0, 1)/sqrt 2 + (0, 0, 1), which Mesa derives.
  write_text(dir / "cases/moved.yaml",
             "lights:\n  - index: 0\n    position: [1, 0, 1, 0]\nenable: [lighting]\n"
             "draws:\n  - mesh: {grid: {n: 1, size: 1}}\n");
  const CommandResult r = run_cases_of(dir);
  INFO(r.output);
  const YAML::Node json = YAML::LoadFile((dir / "out/results.json").string());
  const std::optional<YAML::Node> found = probe_record(json["results"]);
  REQUIRE(found);
  const YAML::Node rec = *found;
  for (const YAML::Node& m : rec["builtin_state"]["per_member"]) {
    if (m["member"].as<std::string>() != "gl_LightSource[0].halfVector") continue;
    CHECK(m["checked"].as<int>() == 1);
    CHECK(m["mismatches"].as<int>() == 0);
    CHECK(m["known"].as<int>() == 0);
  }
  std::string known;
  for (const YAML::Node& k : rec["builtin_state"]["known"]) known += k.as<std::string>() + "\n";
  CHECK_THAT(known, !Catch::Contains("gl_LightSource[0].halfVector"));
  CHECK_THAT(known, Catch::Contains("gl_LightSource[1].halfVector"));  // still at its default
}

TEST_CASE("run: a case compared on the CPU references only is not probed") {
  const fs::path dir = fresh_dir("builtin_state_cpu_only");
  write_text(dir / "cases/cpu.yaml",
             "lights:\n  - index: 0\nenable: [lighting]\ndraws:\n  - mesh: {grid: {n: 1}}\n"
             "expect:\n  compare:\n    - {expected: reference, actual: reference-float}\n");
  const CommandResult r = run_cases_of(dir);
  INFO(r.output);
  CHECK(r.exit_code == 0);
  const YAML::Node json = YAML::LoadFile((dir / "out/results.json").string());
  CHECK(json["results"].size() == 1);
  CHECK_FALSE(probe_record(json["results"]));
}

}  // namespace
}  // namespace glc::test
