// glconform bench [CASES...] [--backends A,B] [--repeat N] [--size WxH] [--out DIR]
// glconform bench --sweep [--scenes S] [--slices N,M] [--sizes N,M] [--shadings A,B] ...
//
// The speed vs accuracy sweep (docs/architecture.md: "Users trade speed for accuracy: the tool
// measures that trade"). Every case is loaded before anything renders, so bad input exits 2 with
// nothing written. Exit 0 when every render succeeded or was not supported here (a backend this
// machine lacks is reported, not a failure of the sweep); 1 when a render failed, crashed or
// timed out (shown in the table, left out of the CSV and the plot).
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "harness/backends/catalog.h"
#include "harness/bench/bench_cases.h"
#include "harness/bench/bench_report.h"
#include "harness/bench/bench_sweep.h"
#include "harness/bench/feature_cost.h"
#include "harness/bench/sweep_findings.h"
#include "harness/bench/sweep_plot.h"
#include "harness/bench/sweep_report.h"
#include "harness/bench/sweep_run.h"
#include "harness/case/case_files.h"
#include "harness/case/load_case.h"
#include "harness/cli/bad_input.h"
#include "harness/cli/bench_options.h"
#include "harness/cli/cli.h"
#include "harness/report/atomic_file.h"

namespace glc {
namespace {

constexpr const char* kUsage =
    "usage: glconform bench [CASES...] [--backends A,B] [--repeat N] [--size WxH] [--out DIR] "
    "[--cases-root DIR] | bench --sweep [--scenes S,T] [--slices N,M] [--sizes N,M] "
    "[--shadings A,B] [--precisions A,B] [--backends A,B] [--repeat N] [--out DIR] | bench "
    "--features [--size WxH] [--repeat N] [--out DIR]";

SweepOptions sweep_options_of(const BenchOptions& b) {
  SweepOptions o;
  o.scenes = b.scenes;
  if (!b.slices.empty()) o.slices = b.slices;
  if (!b.sizes.empty()) o.sizes = b.sizes;
  o.shadings = b.shadings;
  o.precisions = b.precisions;
  o.backends = b.backends;
  o.repeat = b.repeat;
  o.out_dir = b.out_dir;
  if (selected_methods(o).empty())
    throw std::invalid_argument("no sweep method matches --backends, --shadings and --precisions");
  return o;
}

// The ground-truth sweep: DIR/sweep.csv, sweep.md (the table, then the trade in numbers) and
// sweep.svg; the findings are printed. Exit 1 when a point failed (not_supported is not).
int run_sweep_command(const SweepOptions& options) {
  try {
    const std::vector<SweepPoint> points = run_sweep(options, stderr);
    const std::string findings = sweep_findings(points);
    const std::string dir = options.out_dir;
    write_file_atomically(dir + "/sweep.csv", sweep_csv(points));
    write_file_atomically(dir + "/sweep.svg", sweep_svg(points));
    write_file_atomically(dir + "/sweep.md", "## The sweep\n\n" + sweep_markdown(points) +
                                                 "\n## Where each method stops paying\n\n```\n" +
                                                 findings + "```\n\n## The trade in numbers\n" +
                                                 sweep_trade_tables(points));
    std::printf("%s\ncsv: %s\ntable: %s\nplot: %s\n", findings.c_str(),
                std::filesystem::absolute(dir + "/sweep.csv").string().c_str(),
                std::filesystem::absolute(dir + "/sweep.md").string().c_str(),
                std::filesystem::absolute(dir + "/sweep.svg").string().c_str());
    for (const SweepPoint& p : points)
      if (p.failure && p.failure->kind != RenderFailure::Kind::not_supported) return 1;
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glconform bench: %s\n", e.what());
    return 1;
  }
}

// The named cases, or the built-in set written under DIR/cases so the sweep can be repeated
// on exactly those files.
std::vector<LoadedCase> load_cases(BenchOptions& options) {
  std::vector<std::string> files;
  if (options.cases.empty()) {
    options.cases_root = options.out_dir + "/cases";
    files = write_builtin_bench_cases(options.cases_root);
  } else {
    files = discover_case_files(options.cases);
  }
  if (files.empty()) throw std::invalid_argument("no case file found");
  std::vector<LoadedCase> loaded;
  for (const std::string& f : files)
    loaded.push_back(load_case(f, options.cases_root, backend_vocabulary()));
  return loaded;
}

bool any_failure(const std::vector<BenchCase>& cases) {
  for (const BenchCase& c : cases)
    for (const BenchRow& r : c.rows)
      if (r.failure && r.failure->kind != RenderFailure::Kind::not_supported) return true;
  return false;
}

// The cost of each feature to the reference: DIR/features.md, also printed.
int run_features_command(const BenchOptions& options) {
  try {
    const int size = options.size ? options.size->width : 512;
    const std::string md = feature_cost_markdown(
        measure_feature_costs(options.out_dir, size, options.repeat), size, options.repeat);
    write_file_atomically(options.out_dir + "/features.md", md);
    std::printf("%s\nreport: %s\n", md.c_str(),
                std::filesystem::absolute(options.out_dir + "/features.md").string().c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glconform bench: %s\n", e.what());
    return 1;
  }
}

}  // namespace

int cmd_bench(const Args& args) {
  BenchOptions options;
  SweepOptions sweep;
  std::vector<LoadedCase> loaded;
  if (const auto exit = bad_input_exit("bench", kUsage, [&] {
        options = parse_bench_options(args);
        if (options.sweep)
          sweep = sweep_options_of(options);
        else
          loaded = load_cases(options);
      }))
    return *exit;
  if (options.sweep) return run_sweep_command(sweep);
  if (options.features) return run_features_command(options);
  for (const LoadedCase& c : loaded) print_warnings(c.warnings);
  try {
    std::vector<BenchCase> cases;
    for (const LoadedCase& c : loaded) cases.push_back(bench_case(c, options, stderr));
    const std::string csv = options.out_dir + "/bench.csv", svg = options.out_dir + "/bench.svg";
    write_file_atomically(csv, bench_csv(cases));
    write_file_atomically(svg, bench_svg(cases));
    std::printf("\n%s\ncsv: %s\nplot: %s\n", bench_table(cases).c_str(),
                std::filesystem::absolute(csv).string().c_str(),
                std::filesystem::absolute(svg).string().c_str());
    return any_failure(cases) ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glconform bench: %s\n", e.what());
    return 1;
  }
}

}  // namespace glc
