#include <catch2/catch.hpp>
#include <set>

#include "harness/backends/catalog.h"
#include "harness/suite/run_plan.h"
#include "harness/text/shard.h"

namespace glc {
namespace {

std::string suite_root() {
  return std::string(GLC_SOURCE_DIR) + "/cases";
}

std::set<std::string> names_of(const std::vector<PlannedCase>& plan) {
  std::set<std::string> names;
  for (const PlannedCase& c : plan) names.insert(c.loaded.name);
  return names;
}

TEST_CASE("shards of the real suite are disjoint and their union is the whole suite") {
  RunSelection all;
  all.paths = {suite_root()};
  all.cases_root = suite_root();
  const std::set<std::string> everything = names_of(plan_run(all));
  REQUIRE(everything.size() > 10);
  for (int n : {2, 3, 7}) {
    std::set<std::string> seen;
    std::size_t total = 0;
    for (int i = 1; i <= n; ++i) {
      RunSelection shard = all;
      shard.shard_index = i;
      shard.shard_count = n;
      const std::set<std::string> part = names_of(plan_run(shard));
      total += part.size();
      seen.insert(part.begin(), part.end());
    }
    INFO("shards: " << n);
    CHECK(total == everything.size());  // no case in two shards
    CHECK(seen == everything);          // no case in none
  }
}

TEST_CASE("a case stays in its shard whatever else the suite holds") {
  CHECK(in_shard("spot/edge", 1, 1));
  int shard_of_edge = 0;
  for (int i = 1; i <= 4; ++i)
    if (in_shard("spot/edge", i, 4)) shard_of_edge = i;
  CHECK(shard_of_edge != 0);
  CHECK(in_shard("spot/edge", shard_of_edge, 4));
}

LoadedCase load(const std::string& name) {
  return load_case(suite_root() + "/" + name + ".yaml", suite_root(), backend_vocabulary());
}

TEST_CASE("default comparisons pit every Mesa path against the reference that models it") {
  const auto plan = plan_comparisons(load("basics/ambient_only"), {});
  REQUIRE(plan.size() == 6);
  std::set<std::string> pairs;
  for (const PlannedComparison& c : plan)
    pairs.insert(c.expected.label() + " vs " + c.actual.label());
  CHECK(pairs == std::set<std::string>{
                     "reference vs osmesa", "reference vs egl", "reference vs glsl-gouraud",
                     "reference[softpipe] vs osmesa-softpipe", "reference-phong vs glsl-phong",
                     "reference-phong vs glsl-phong-builtins"});
  CHECK(plan[0].tolerance.threshold == 1);
  CHECK(plan[0].tolerance.edge == 1);
}

TEST_CASE("the backends option keeps the comparisons whose actual side is listed") {
  const auto plan = plan_comparisons(load("basics/ambient_only"), {"egl", "glsl-phong"});
  REQUIRE(plan.size() == 2);
  CHECK(plan[0].actual.backend == "egl");
  CHECK(plan[1].expected.backend == "reference-phong");
}

TEST_CASE("each render is planned once even when several comparisons use it") {
  PlannedCase c{load("basics/ambient_only"), {}};
  c.comparisons = plan_comparisons(c.loaded, {});
  // reference, reference[softpipe], reference-phong and the six Mesa backends.
  CHECK(c.renders().size() == 9);
}

TEST_CASE("bad selections are refused before anything loads") {
  RunSelection s;
  s.paths = {suite_root()};
  s.cases_root = suite_root();
  s.backends = {"nosuch"};
  CHECK_THROWS_WITH(plan_run(s), Catch::Contains("unknown backend 'nosuch'"));
  s.backends = {};
  s.shard_index = 0;
  CHECK_THROWS_AS(plan_run(s), std::invalid_argument);
  s.shard_index = 1;
  s.filter = "(";
  CHECK_THROWS_WITH(plan_run(s), Catch::Contains("not a regular expression"));
  s.filter = "";
  s.paths = {suite_root() + "/no_such_folder"};
  CHECK_THROWS_WITH(plan_run(s), Catch::Contains("no such case file or folder"));
}

}  // namespace
}  // namespace glc
