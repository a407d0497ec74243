// glconform bench [CASES...] [--backends A,B] [--repeat N] [--size WxH] [--out DIR]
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
    "[--cases-root DIR]";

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

}  // namespace

int cmd_bench(const Args& args) {
  BenchOptions options;
  std::vector<LoadedCase> loaded;
  if (const auto exit = bad_input_exit("bench", kUsage, [&] {
        options = parse_bench_options(args);
        loaded = load_cases(options);
      }))
    return *exit;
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
