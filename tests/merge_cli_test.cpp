// glconform merge end to end: cases of the suite run once whole and once as three shards, the
// shards merged, and the merged report compared with the single run's; and the sets of shards
// merge must refuse.
#include <catch2/catch.hpp>
#include <regex>

#include "harness/report/json_report.h"
#include "harness/report/results_reader.h"
#include "harness/report/summary.h"
#include "tests/run_helpers.h"

namespace glc::test {
namespace {

// Small cases of the suite with hand-derived probes, recorded deviations (one of them in the
// built-in state probe) and a spotlight; a GLSL backend among the backends turns the built-in
// state probe on.
const char* const kCases[] = {"ambient/global",
                              "attenuation/linear",
                              "basics/ambient_diffuse",
                              "basics/specular_32",
                              "builtins/half_vector_default_light",
                              "color_material/back_only",
                              "spot/edge"};

std::string suite_root() {
  return std::string(GLC_SOURCE_DIR) + "/cases";
}

std::string run_args(const fs::path& out, const std::string& more = "") {
  std::string args = "run";
  for (const char* name : kCases) args += " '" + suite_root() + "/" + name + ".yaml'";
  return args + " --cases-root '" + suite_root() + "' --backends osmesa,glsl-phong -j2 --out '" +
         out.string() + "' --junit '" + (out / "junit.xml").string() + "' " + more;
}

// What may differ between one run and merged shards: timings, the command, the start, the
// shard records.
RunReport without_run_details(RunReport r) {
  r.command.clear();
  r.started_utc.clear();
  r.elapsed_seconds = 0;
  r.shard.reset();
  r.merged_shards.clear();
  for (ComparisonRecord& c : r.records)
    c.expected.seconds = c.actual.seconds = c.compare_seconds = 0;
  return r;
}

// The JUnit file without times and attachment paths (absolute, under each report's folder).
std::string junit_without_run_details(const std::string& xml) {
  const std::string no_times = std::regex_replace(xml, std::regex(" time=\"[^\"]*\""), "");
  return std::regex_replace(no_times, std::regex("\\[\\[ATTACHMENT\\|[^\\]]*\\]\\]"), "");
}

TEST_CASE("merge: three shards merged equal one run in statuses, totals, pairs and order") {
  const fs::path dir = fresh_dir("merge_equal");
  const CommandResult whole = run_glconform(run_args(dir / "whole"));
  INFO(whole.output);
  REQUIRE((whole.exit_code == 0 || whole.exit_code == 1));
  for (int i = 1; i <= 3; ++i) {
    const fs::path out = dir / ("shard-" + std::to_string(i));
    const CommandResult shard = run_glconform(run_args(out, "--shard " + std::to_string(i) + "/3"));
    INFO(shard.output);
    REQUIRE((shard.exit_code == 0 || shard.exit_code == 1));
  }
  // Given in another order than the shards': the merged order is the run's, not the arguments'.
  const fs::path merged_dir = dir / "merged";
  const CommandResult merged =
      run_glconform("merge '" + (dir / "shard-3").string() + "' '" + (dir / "shard-1").string() +
                    "' '" + (dir / "shard-2").string() + "' --out '" + merged_dir.string() +
                    "' --junit '" + (merged_dir / "junit.xml").string() + "'");
  INFO(merged.output);
  CHECK(merged.exit_code == whole.exit_code);
  CHECK_THAT(merged.output, Catch::Contains("7 of 7 cases"));

  const RunReport one = read_results_json((dir / "whole/results.json").string());
  const RunReport joined = read_results_json((merged_dir / "results.json").string());
  REQUIRE(one.records.size() > 7);
  REQUIRE(joined.records.size() == one.records.size());
  for (std::size_t i = 0; i < one.records.size(); ++i) {
    INFO("record " << i);
    CHECK(joined.records[i].case_info.name == one.records[i].case_info.name);
    CHECK(joined.records[i].pair() == one.records[i].pair());
    CHECK(status_name(joined.records[i].status) == std::string(status_name(one.records[i].status)));
  }
  CHECK(joined.cases_total == one.cases_total);
  CHECK(joined.cases_done == one.cases_done);
  CHECK(joined.complete);
  // Everything else too: counts, coverage, statistics, probes, the built-in state probe.
  CHECK(results_json(without_run_details(joined)) == results_json(without_run_details(one)));
  CHECK(summary_table(without_run_details(joined)) == summary_table(without_run_details(one)));
  CHECK(junit_without_run_details(read_text(merged_dir / "junit.xml")) ==
        junit_without_run_details(read_text(dir / "whole/junit.xml")));
  CHECK(fs::exists(merged_dir / "report.html"));
  bool builtin_state = false;
  for (const ComparisonRecord& r : joined.records) {
    builtin_state = builtin_state || r.builtin_state.has_value();
    for (const std::string* image : {&r.expected.image, &r.actual.image, &r.heatmap})
      if (!image->empty()) CHECK(fs::is_regular_file(merged_dir / *image));
  }
  CHECK(builtin_state);
  REQUIRE(joined.merged_shards.size() == 3);
  CHECK(joined.merged_shards[0].shard.index == 1);
  CHECK(joined.merged_shards[0].dir == (dir / "shard-1").string());

  // A run's results.json read back and written again is the same file, byte for byte.
  CHECK(results_json(one) == read_text(dir / "whole/results.json"));
  CHECK(results_json(joined) == read_text(merged_dir / "results.json"));
}

// Compares the reference with its own float variant: no GL needed.
const std::string kFloatCompare =
    "expect:\n  compare:\n    - {expected: reference, actual: reference-float}\n";

TEST_CASE("merge: a missing shard, a duplicated shard and a folder without results.json exit 2") {
  const fs::path dir = fresh_dir("merge_refused");
  for (const char* name : {"a", "b", "c", "d", "e", "f"})
    write_text(dir / "cases/demo" / (std::string(name) + ".yaml"), sphere_case(kFloatCompare));
  const std::string cases = (dir / "cases").string();
  const auto shard = [&](int i, int n) {
    const fs::path out = dir / ("s" + std::to_string(i) + "of" + std::to_string(n));
    const CommandResult r = run_glconform("run '" + cases + "' --cases-root '" + cases +
                                          "' --shard " + std::to_string(i) + "/" +
                                          std::to_string(n) + " --out '" + out.string() + "'");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    return "'" + out.string() + "'";
  };
  const std::string s1 = shard(1, 3), s2 = shard(2, 3), s3 = shard(3, 3), t1 = shard(1, 2);
  const std::string out = " --out '" + (dir / "merged").string() + "'";
  fs::create_directories(dir / "empty");

  const CommandResult missing = run_glconform("merge " + s1 + " " + s3 + out);
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.output,
             Catch::Contains("shard 2/3 is missing; merge needs the folder of every shard of 3"));
  const CommandResult twice = run_glconform("merge " + s1 + " " + s2 + " " + s2 + " " + s3 + out);
  CHECK(twice.exit_code == 2);
  CHECK_THAT(twice.output, Catch::Contains("shard 2/3 is given twice"));
  const CommandResult no_results =
      run_glconform("merge " + s1 + " '" + (dir / "empty").string() + "'" + out);
  CHECK(no_results.exit_code == 2);
  CHECK_THAT(no_results.output, Catch::Contains((dir / "empty").string() + ": no results.json"));
  const CommandResult splits = run_glconform("merge " + s1 + " " + s2 + " " + s3 + " " + t1 + out);
  CHECK(splits.exit_code == 2);
  CHECK_THAT(splits.output, Catch::Contains("come from different splits"));
  const CommandResult no_out = run_glconform("merge " + s1 + " " + s2 + " " + s3);
  CHECK(no_out.exit_code == 2);
  CHECK_THAT(no_out.output, Catch::Contains("--out DIR is required"));
  CHECK_THAT(no_out.output, Catch::Contains("usage: glconform merge"));
  CHECK_FALSE(fs::exists(dir / "merged"));

  // An interrupted shard: refused, or merged as incomplete (exit 1) when allowed.
  const fs::path s2_json = dir / "s2of3/results.json";
  const std::string text = read_text(s2_json);
  write_text(s2_json,
             std::regex_replace(text, std::regex("\"complete\": true"), "\"complete\": false"));
  const CommandResult incomplete = run_glconform("merge " + s1 + " " + s2 + " " + s3 + out);
  CHECK(incomplete.exit_code == 2);
  CHECK_THAT(incomplete.output, Catch::Contains("(shard 2/3) is incomplete"));
  CHECK_FALSE(fs::exists(dir / "merged"));
  const CommandResult allowed =
      run_glconform("merge " + s1 + " " + s2 + " " + s3 + out + " --allow-incomplete");
  CHECK(allowed.exit_code == 1);
  CHECK_THAT(allowed.output, Catch::Contains("(incomplete)"));

  // A results.json that is not one: its FILE:LINE:COL.
  write_text(s2_json, text.substr(0, text.size() / 2));
  const CommandResult broken = run_glconform("merge " + s1 + " " + s2 + " " + s3 + out);
  CHECK(broken.exit_code == 2);
  CHECK_THAT(broken.output, Catch::Contains(s2_json.string() + ":"));
}

}  // namespace
}  // namespace glc::test
