// The options of glconform run in the spellings people type, parsed without running anything.
#include <catch2/catch.hpp>

#include "harness/cli/option_tokens.h"
#include "harness/cli/run_options.h"

namespace glc {
namespace {

TEST_CASE("run options: the documented flags in the spellings people type") {
  const RunOptions o = parse_run_options({"cases/spot", "cases/lights/light_0.yaml", "-j2",
                                          "--shard=2/4", "--backends", "osmesa,egl", "--filter",
                                          "edge", "--out", "OUT", "--junit", "J.xml"});
  CHECK(o.selection.paths == std::vector<std::string>{"cases/spot", "cases/lights/light_0.yaml"});
  CHECK(o.runner.jobs == 2);
  CHECK(o.selection.shard_index == 2);
  CHECK(o.selection.shard_count == 4);
  CHECK(o.selection.backends == std::vector<std::string>{"osmesa", "egl"});
  CHECK(o.selection.filter == "edge");
  CHECK(o.runner.out_dir == "OUT");
  CHECK(o.runner.junit == "J.xml");
}

TEST_CASE("run options: defaults are the whole suite, one job, no shard") {
  const RunOptions o = parse_run_options({});
  CHECK(o.selection.paths == std::vector<std::string>{"cases"});
  CHECK(o.runner.jobs == 1);
  CHECK(o.selection.shard_count == 1);
  CHECK(o.runner.junit.empty());
}

TEST_CASE("run options: malformed values name the option") {
  CHECK_THROWS_WITH(parse_run_options({"-j", "two"}), Catch::Contains("-j must be a whole number"));
  CHECK_THROWS_WITH(parse_run_options({"--shard", "2"}), Catch::Contains("--shard must be I/N"));
  CHECK_THROWS_WITH(parse_run_options({"--out"}), Catch::Contains("--out needs a value"));
  CHECK_THROWS_WITH(parse_run_options({"--color", "x"}), Catch::Contains("unknown option"));
}

}  // namespace
}  // namespace glc

namespace glc {
namespace {

TEST_CASE("a timeout is seconds in (0, 3600]: nothing that would turn the limit off") {
  CHECK(parse_timeout("--timeout", "2.5") == 2.5);
  CHECK(parse_timeout("--timeout", "3600") == 3600);
  for (const char* bad : {"nan", "inf", "-inf", "1e308", "3600.5", "0", "-1", "", "5s"}) {
    INFO(bad);
    CHECK_THROWS_WITH(
        parse_timeout("--timeout", bad),
        "--timeout must be a number of seconds in (0, 3600], got '" + std::string(bad) + "'");
  }
}

}  // namespace
}  // namespace glc
