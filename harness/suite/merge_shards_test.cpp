#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "harness/suite/merge_images.h"
#include "harness/suite/merge_shards.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

ComparisonRecord record(const std::string& name, const std::string& actual, Status status) {
  ComparisonRecord r;
  r.case_info.name = name;
  r.case_info.path = "cases/" + name + ".yaml";
  r.expected.variant = "reference";
  r.actual.variant = actual;
  r.status = status;
  return r;
}

// Shard I/N holding the cases `names`, each compared on osmesa and egl.
ShardReport shard(int index, int count, const std::vector<std::string>& names) {
  ShardReport s;
  s.dir = "shard-" + std::to_string(index);
  s.report.shard = ShardInfo{index, count};
  s.report.complete = true;
  s.report.cases_total = static_cast<int>(names.size());
  s.report.cases_done = s.report.cases_total;
  s.report.elapsed_seconds = index;
  s.report.started_utc = "2026-12-16T0" + std::to_string(9 - index) + ":00:00Z";
  for (const std::string& n : names) {
    s.report.records.push_back(record(n, "osmesa", Status::pass));
    s.report.records.push_back(record(n, "egl", Status::pass));
  }
  return s;
}

MergeOptions out(const std::string& dir = "merged") {
  MergeOptions o;
  o.out_dir = dir;
  o.command = "glconform merge";
  return o;
}

TEST_CASE("merged records are in plan order: by case file, each case's records together") {
  const std::vector<ShardReport> shards = {shard(2, 2, {"b/x", "d/y"}),
                                           shard(1, 2, {"a/z", "c/w"})};
  check_shards(shards, out());
  const RunReport merged = merge_reports(shards, out());
  std::vector<std::string> order;
  for (const ComparisonRecord& r : merged.records)
    order.push_back(r.case_info.name + " " + r.pair());
  CHECK(order == std::vector<std::string>{"a/z reference vs osmesa", "a/z reference vs egl",
                                          "b/x reference vs osmesa", "b/x reference vs egl",
                                          "c/w reference vs osmesa", "c/w reference vs egl",
                                          "d/y reference vs osmesa", "d/y reference vs egl"});
  CHECK(merged.cases_total == 4);
  CHECK(merged.cases_done == 4);
  CHECK(merged.complete);
  CHECK(merged.elapsed_seconds == 3);
  CHECK(merged.started_utc == "2026-12-16T07:00:00Z");  // the earliest shard's start
  CHECK_FALSE(merged.shard);
  REQUIRE(merged.merged_shards.size() == 2);
  CHECK(merged.merged_shards[0].shard.index == 1);
  CHECK(merged.merged_shards[0].dir == "shard-1");
  CHECK(merged.merged_shards[1].cases == 2);
  CHECK(merge_exit_code(merged) == 0);
}

TEST_CASE("a failure in any shard makes the merged report fail") {
  std::vector<ShardReport> shards = {shard(1, 2, {"a"}), shard(2, 2, {"b"})};
  shards[1].report.records[1].status = Status::crash;
  CHECK(merge_exit_code(merge_reports(shards, out())) == 1);
}

TEST_CASE("a set that is not one run's shards is refused, naming the problem") {
  CHECK_THROWS_WITH(check_shards({shard(1, 3, {"a"}), shard(3, 3, {"c"})}, out()),
                    "shard 2/3 is missing; merge needs the folder of every shard of 3");
  CHECK_THROWS_WITH(check_shards({shard(2, 4, {"a"})}, out()),
                    "shards 1/4, 3/4, 4/4 are missing; merge needs the folder of every shard of 4");
  std::vector<ShardReport> twice = {shard(1, 2, {"a"}), shard(2, 2, {"b"}), shard(2, 2, {"c"})};
  twice[2].dir = "again";
  CHECK_THROWS_WITH(check_shards(twice, out()), "shard 2/2 is given twice: shard-2 and again");
  CHECK_THROWS_WITH(check_shards({shard(1, 2, {"a"}), shard(2, 3, {"b"})}, out()),
                    "shard-1 (shard 1/2) and shard-2 (shard 2/3) come from different splits; "
                    "every shard must come from the same --shard I/N");
  CHECK_THROWS_WITH(check_shards({shard(1, 2, {"a", "b"}), shard(2, 2, {"b"})}, out()),
                    "case b is in both shard-1 (shard 1/2) and shard-2 (shard 2/2)");
  std::vector<ShardReport> merged_input = {shard(1, 1, {"a"})};
  merged_input[0].report.shard.reset();
  CHECK_THROWS_WITH(check_shards(merged_input, out()), Catch::Contains("records no shard"));
  CHECK_THROWS_WITH(check_shards({shard(1, 1, {"a"})}, out("")), "--out DIR is required");
}

TEST_CASE("shards of different selections are refused; the merge keeps the selection") {
  std::vector<ShardReport> shards = {shard(1, 2, {"a"}), shard(2, 2, {"b"})};
  const SelectionInfo all{{"cases"}, "cases", {}, ""};
  shards[0].report.selection = shards[1].report.selection = all;
  CHECK_NOTHROW(check_shards(shards, out()));
  CHECK(merge_reports(shards, out()).selection == all);
  shards[1].report.selection->backends = {"osmesa"};
  CHECK_THROWS_WITH(check_shards(shards, out()),
                    Catch::Contains("ran different selections") &&
                        Catch::Contains("[cases --cases-root cases --backends osmesa]"));
  shards[1].report.selection = all;
  shards[1].report.selection->filter = "^spot/";
  CHECK_THROWS_WITH(check_shards(shards, out()), Catch::Contains("--filter ^spot/"));
  shards[1].report.selection.reset();
  CHECK_THROWS_WITH(check_shards(shards, out()), Catch::Contains("(no selection recorded)"));
}

TEST_CASE("an incomplete shard is refused unless allowed, and then the merge is incomplete") {
  std::vector<ShardReport> shards = {shard(1, 2, {"a"}), shard(2, 2, {"b"})};
  shards[1].report.complete = false;
  shards[1].report.cases_total = 3;
  CHECK_THROWS_WITH(check_shards(shards, out()),
                    "shard-2 (shard 2/2) is incomplete: 1 of 3 cases done (the run was "
                    "interrupted or could not write its report); rerun that shard, or merge with "
                    "--allow-incomplete");
  MergeOptions allowed = out();
  allowed.allow_incomplete = true;
  check_shards(shards, allowed);
  const RunReport merged = merge_reports(shards, allowed);
  CHECK_FALSE(merged.complete);
  CHECK(merged.cases_total == 4);
  CHECK(merged.cases_done == 2);
  CHECK(merge_exit_code(merged) == 1);
}

fs::path fresh(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("glc_merge." + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST_CASE("images must lie inside their shard's folder and exist") {
  CHECK(inside_report("images/spot/a/osmesa.png"));
  CHECK_FALSE(inside_report("../images/a.png"));
  CHECK_FALSE(inside_report("images/../../a.png"));
  CHECK_FALSE(inside_report("/etc/passwd"));
  const fs::path dir = fresh("images");
  std::vector<ShardReport> shards = {shard(1, 1, {"a"})};
  shards[0].dir = dir.string();
  shards[0].report.records[0].heatmap = "../outside.png";
  CHECK_THROWS_WITH(check_shards(shards, out((dir / "out").string())),
                    Catch::Contains("names the image '../outside.png', which is not a path inside "
                                    "its folder"));
  shards[0].report.records[0].heatmap = "images/a/heat.png";
  CHECK_THROWS_WITH(check_shards(shards, out((dir / "out").string())),
                    (dir / "images/a/heat.png").string() + " is missing, and " +
                        (dir / "results.json").string() + " names it");
  CHECK_THROWS_WITH(check_shards(shards, out(dir.string())),
                    Catch::Contains("is the folder of " + dir.string() + " (shard 1/1)"));
}

TEST_CASE("an image is placed whole under its path, as a hard link where it can be") {
  const fs::path dir = fresh("place");
  std::ofstream(dir / "from.png") << "png bytes";
  place_file((dir / "from.png").string(), (dir / "out/images/a/b.png").string());
  std::ifstream in(dir / "out/images/a/b.png");
  CHECK(std::string(std::istreambuf_iterator<char>(in), {}) == "png bytes");
  CHECK(fs::equivalent(dir / "from.png", dir / "out/images/a/b.png"));
  place_file((dir / "from.png").string(), (dir / "out/images/a/b.png").string());  // again
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir / "out/images/a")) ++entries;
  CHECK(entries == 1);  // no temporary file left
}

}  // namespace
}  // namespace glc
