// `glconform bench`: the CSV's columns and rows, accuracy measured against the double reference
// (zero for the reference itself), the SVG plot, --size, the built-in case set, and bad input
// refused with exit 2 and nothing written. Timings are measured but never asserted: the
// machine is shared and noisy.
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "harness/bench/bench_sweep.h"
#include "tests/run_helpers.h"

namespace glc::test {
namespace {

const char* kHeader =
    "case,backend,width,height,repeat,median_ms,min_ms,max_ms,max_diff_lsb,over_1lsb,psnr,"
    "renderer";

// The first 11 fields of a CSV row (the renderer, last, may be quoted with commas in it).
std::vector<std::string> leading_fields(const std::string& row) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (int i = 0; i < 11; ++i) {
    const std::size_t comma = row.find(',', start);
    fields.push_back(row.substr(start, comma - start));
    start = comma + 1;
  }
  return fields;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST_CASE("bench writes one CSV row per case x backend and an SVG plot") {
  const fs::path dir = fresh_dir("bench-tiny");
  write_text(dir / "cases" / "tiny.yaml", sphere_case());
  const CommandResult r =
      run_glconform("bench " + (dir / "cases" / "tiny.yaml").string() +
                    " --backends reference,osmesa --repeat 2 --out " + (dir / "out").string() +
                    " --cases-root " + (dir / "cases").string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const std::vector<std::string> rows = lines_of(read_text(dir / "out" / "bench.csv"));
  REQUIRE(rows.size() == 3);
  CHECK(rows[0] == kHeader);
  const std::vector<std::string> reference = leading_fields(rows[1]);
  CHECK(reference[0] == "tiny");
  CHECK(reference[1] == "reference");
  CHECK(reference[2] == "32");
  CHECK(reference[3] == "32");
  CHECK(reference[4] == "2");
  CHECK(reference[8] == "0");  // the reference against itself
  CHECK(reference[9] == "0");
  CHECK(reference[10] == "inf");
  const std::vector<std::string> osmesa = leading_fields(rows[2]);
  CHECK(osmesa[1] == "osmesa");
  CHECK(std::stod(osmesa[5]) > 0);
  CHECK(std::stod(osmesa[6]) <= std::stod(osmesa[5]));
  CHECK(std::stod(osmesa[5]) <= std::stod(osmesa[7]));
  CHECK(rows[2].find("llvmpipe") != std::string::npos);  // the child ran the llvmpipe driver
  const std::string svg = read_text(dir / "out" / "bench.svg");
  CHECK(svg.rfind("<svg", 0) == 0);
  CHECK(svg.find("</svg>") != std::string::npos);
  CHECK(svg.find("<circle") != std::string::npos);
  // The table states the ratio to the reference timed in the same run.
  CHECK(r.output.find("time/ref") != std::string::npos);
}

TEST_CASE("bench --size overrides the case's framebuffer size") {
  const fs::path dir = fresh_dir("bench-size");
  write_text(dir / "tiny.yaml", sphere_case());
  const CommandResult r = run_glconform("bench " + (dir / "tiny.yaml").string() +
                                        " --backends reference-float --repeat 1 --size 24x16 "
                                        "--out " +
                                        (dir / "out").string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const std::vector<std::string> rows = lines_of(read_text(dir / "out" / "bench.csv"));
  REQUIRE(rows.size() == 2);
  const std::vector<std::string> row = leading_fields(rows[1]);
  CHECK(row[1] == "reference-float");
  CHECK(row[2] == "24");
  CHECK(row[3] == "16");
}

TEST_CASE("bench times a submit-path variant against the reference of its shading") {
  const fs::path dir = fresh_dir("bench-submit");
  write_text(dir / "tiny.yaml", sphere_case());
  const CommandResult r =
      run_glconform("bench " + (dir / "tiny.yaml").string() +
                    " --backends reference,osmesa@vbo --repeat 1 --out " + (dir / "out").string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const std::vector<std::string> rows = lines_of(read_text(dir / "out" / "bench.csv"));
  REQUIRE(rows.size() == 3);
  CHECK(leading_fields(rows[2])[1] == "osmesa@vbo");
}

TEST_CASE("bench without cases sweeps the built-in set and keeps its files") {
  const fs::path dir = fresh_dir("bench-builtin");
  const CommandResult r =
      run_glconform("bench --backends reference --repeat 1 --size 16x16 --out " + dir.string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const std::vector<std::string> rows = lines_of(read_text(dir / "bench.csv"));
  REQUIRE(rows.size() == 5);
  for (const char* name : {"one_light", "eight_lights", "spot_attenuation", "phong_sphere"})
    CHECK(fs::exists(dir / "cases" / "bench" / (std::string(name) + ".yaml")));
  CHECK(leading_fields(rows[1])[0] == "bench/one_light");
}

TEST_CASE("bench refuses bad input with exit 2 and writes nothing") {
  const fs::path dir = fresh_dir("bench-bad");
  write_text(dir / "good.yaml", sphere_case());
  write_text(dir / "bad.yaml", "draws:\n  - mesh: {sphere: {radius: 1}}\nshinyness: 3\n");
  const std::string out = " --out " + (dir / "out").string();
  const std::string good = (dir / "good.yaml").string();
  struct Bad {
    std::string args;
    std::string message;
  };
  const Bad bad[] = {
      {good + " --backends reference,osmesaa", "unknown backend 'osmesaa'"},
      {good + " --backends osmesa@immediate", "unknown backend 'osmesa@immediate'"},
      {good + " --repeat 0", "--repeat must be a whole number >= 1"},
      {good + " --size 512", "--size must be WxH"},
      {good + " --size 9000x10", "--size must be WxH"},
      {good + " --frobnicate 1", "unknown option '--frobnicate'"},
      {(dir / "missing.yaml").string(), "no such case file or folder"},
      {(dir / "bad.yaml").string(), "bad.yaml:3:1: unknown key 'shinyness'"},
  };
  for (const Bad& b : bad) {
    const CommandResult r = run_glconform("bench " + b.args + out);
    INFO(b.args << "\n" << r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find(b.message) != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "out"));
  }
}

}  // namespace
}  // namespace glc::test
