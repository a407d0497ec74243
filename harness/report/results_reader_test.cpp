#include <catch2/catch.hpp>
#include <limits>

#include "harness/case/load_case.h"
#include "harness/report/json_report.h"
#include "harness/report/results_reader.h"

namespace glc {
namespace {

// A report with every member the writer knows: a compared record with an infinite PSNR, a
// render that failed, probes of both colour widths and one outside the image, the built-in
// state probe, a known deviation, the shard and merged shards, and text that needs escapes.
RunReport everything() {
  RunReport report;
  report.out_dir = "/tmp/glc-reader-test";
  report.command = "glconform run cases --shard 2/3 --out \"x y\"";
  report.headline = "score: 7 / 10";
  report.started_utc = "2026-12-16T09:00:00Z";
  report.complete = true;
  report.cases_total = 2;
  report.cases_done = 2;
  report.elapsed_seconds = 12.3456789012345;
  report.shard = ShardInfo{2, 3};
  report.selection = SelectionInfo{{"cases/spot", "cases/basics"}, "cases", {"osmesa"}, "^spot/"};
  report.merged_shards = {
      {"shard-1", {1, 3}, "glconform run --shard 1/3", "2026-12-16T08:00:00Z", 4.5, 7},
      {"shard-2", {2, 3}, "glconform run --shard 2/3", "2026-12-16T08:01:00Z", 1.0 / 3, 0}};

  ComparisonRecord a;
  a.case_info = {"spot/a",
                 "cases/spot/a.yaml",
                 "tab\there \"quoted\" \x01 caf\xc3\xa9",
                 {"spot", "night"},
                 {"2.14.1 spotlight", "3.5 rasterization"},
                 2};
  a.tolerance = {3, 0};
  a.status = Status::expected_fail;
  a.message = "max 9 at (3, 7)\nsecond line";
  a.compared = true;
  a.stats.max_difference = 9;
  a.stats.worst = {3, 7, {10, 20, 30, 255}, {10, 20, 39, 255}, 9};
  a.stats.mean = 0.123456789012;
  a.stats.rmse = 1e-7;
  a.stats.psnr = std::numeric_limits<double>::infinity();
  a.stats.compared = 1024;
  a.stats.undefined = 12;
  a.stats.over_threshold = 40;
  a.stats.edge_excused = 30;
  a.stats.failing = 10;
  a.stats.coverage_mismatch = -1;
  a.expected = {"reference", "glconform reference",         "double",
                0.01,        "images/spot/a/reference.png", ""};
  a.actual = {"osmesa", "llvmpipe (LLVM 15.0.6, 256 bits)", "2.1 Mesa 22.3.6",
              0.25,     "images/spot/a/osmesa.png",         ""};
  a.compare_seconds = 0.0005;
  a.heatmap = "images/spot/a/osmesa.heat.png";
  a.error_mask = "images/spot/a/osmesa.mask.png";
  a.deviation_reason = "per-fragment lighting";
  a.deviation_evidence = "spec 2.14.1";
  ProbeRecord rgb;
  rgb.variant = "osmesa";
  rgb.probe = {4, 5, 4, 5, {255, 163, 61, 0}, false, 1, ProbeShading::any, "0.04 + 0.6", 31};
  rgb.outcome = {false, 4, 5, {255, 160, 61, 0}, 3, false};
  ProbeRecord rgba = rgb;
  rgba.probe = {0, 0, 7, 7, {0, 0, 0, 255}, true, 2, ProbeShading::any, "clear", 40};
  rgba.outcome = {true, 1, 2, {0, 0, 0, 255}, 0, false};
  ProbeRecord outside = rgb;
  outside.outcome = {false, 0, 0, {}, 0, true};
  a.probes = {rgb, rgba, outside};

  ComparisonRecord b;
  b.case_info = {"light/b", "cases/light/b.yaml", "", {"light"}, {}, 0};
  b.status = Status::crash;
  b.message = "egl: crash: signal 11";
  b.expected = {"spec", "", "", 0, "", ""};
  b.actual = {"builtin-state", "", "", 0, "", "worker died"};
  BuiltinStateRecord state;
  state.members = 40;
  state.draws = 2;
  state.checked = 70;
  state.matched = 68;
  state.undefined = 10;
  state.mismatches = {"gl_LightSource[0].halfVector at draw 1: 1 vs 2"};
  state.known = {"gl_FrontMaterial.shininess"};
  state.stale = {};
  state.per_member = {
      {"gl_LightSource[0].halfVector", 2, 0, 1, 0, 123456789, 0.75},
      {"gl_LightSource[1].halfVector", 1, 0, 0, 1, std::numeric_limits<long long>::max(), 0}};
  b.builtin_state = state;

  report.records = {a, b};
  return report;
}

TEST_CASE("a results.json read back and written again is byte-identical") {
  const std::string first = results_json(everything());
  const RunReport read = parse_results_json(first, "/tmp/glc-reader-test/results.json");
  CHECK(results_json(read) == first);
  CHECK(read.out_dir == "/tmp/glc-reader-test");
  REQUIRE(read.records.size() == 2);
  CHECK(read.records[0].case_info.probes == 2);
  CHECK(read.records[0].probes[2].outcome.outside);
  CHECK_FALSE(read.records[0].probes[0].probe.check_alpha);
  CHECK(read.records[0].stats.psnr == std::numeric_limits<double>::infinity());
  CHECK(read.records[0].stats.worst.difference == 9);
  CHECK_FALSE(read.records[1].compared);
  REQUIRE(read.records[1].builtin_state);
  CHECK(read.records[1].builtin_state->per_member[0].max_ulps == 123456789);
  REQUIRE(read.shard);
  CHECK(read.shard->index == 2);
  CHECK(read.shard->count == 3);
  REQUIRE(read.merged_shards.size() == 2);
  CHECK(read.merged_shards[1].dir == "shard-2");
}

TEST_CASE("a report without shard, headline or merged shards reads back without them") {
  RunReport report = everything();
  report.shard.reset();
  report.headline.clear();
  report.merged_shards.clear();
  const std::string first = results_json(report);
  const RunReport read = parse_results_json(first, "results.json");
  CHECK(results_json(read) == first);
  CHECK_FALSE(read.shard);
  CHECK(read.out_dir == ".");
}

// The error for `text` replacing `from` in the sample's results.json.
std::string error_for(const std::string& from, const std::string& text) {
  std::string json = results_json(everything());
  const std::size_t at = json.find(from);
  REQUIRE(at != std::string::npos);
  json.replace(at, from.size(), text);
  try {
    parse_results_json(json, "s/results.json");
  } catch (const CaseError& e) {
    return e.what();
  }
  return "no error";
}

TEST_CASE("what is not a results.json is refused at FILE:LINE:COL saying what was expected") {
  CHECK(error_for("\"status\": \"expected-fail\"", "\"status\": \"great\"") ==
        "s/results.json:88:17: unknown status 'great', expected one of pass, expected-fail, "
        "unexpected-pass, fail, probe-fail, timeout, crash, not-supported, skip");
  CHECK(error_for("\"cases_total\": 2", "\"cases_total\": \"2\"") ==
        "s/results.json:8:18: \"cases_total\" must be a number");
  CHECK(error_for("\"complete\": true,", "") ==
        "s/results.json:1:1: no member \"complete\"; expected true or false");
  CHECK(error_for("\"index\": 2", "\"index\": 5") ==
        "s/results.json:10:12: the shard must be I of N with 1 <= I <= N, found 5 of 3");
  CHECK(error_for("\"tool\": \"glconform\"", "\"tool\": \"other\"") ==
        "s/results.json:2:11: \"tool\" must be \"glconform\": this results.json is not "
        "glconform's");
  CHECK_THAT(error_for("\"results\": [", "\"results\": [[[["),
             Catch::StartsWith("s/results.json:"));
  CHECK_THAT(error_for("\"results\": [", "\"results\": [[[["), Catch::Contains("not JSON"));
}

TEST_CASE("a results.json that is missing is refused naming the file") {
  CHECK_THROWS_WITH(read_results_json("/nonexistent/results.json"),
                    "/nonexistent/results.json:1:1: no such file; expected the results.json of a "
                    "glconform run");
}

}  // namespace
}  // namespace glc
