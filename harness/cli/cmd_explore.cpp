// glconform explore [--budget 10m] [--seed S] [--out DIR] [-j N] [--backends A,B] [--scenes N]
//
// The differential fuzzer of docs/explore.md: random scenes on every pair the suite compares,
// each disagreement minimized to a case and triaged by signature. Exit 0 when no new finding
// (only recorded deviations, or nothing), 1 when there is one, 2 bad input, 4 when the report
// could not be written.
#include <cstdio>
#include <stdexcept>

#include "harness/cli/bad_input.h"
#include "harness/cli/cli.h"
#include "harness/cli/explore_options.h"
#include "harness/explore/explore_report.h"

namespace glc {
namespace {

constexpr const char* kUsage =
    "usage: glconform explore [--budget 10m] [--seed S] [--out DIR] [-j N] [--backends A,B] "
    "[--scenes N] [--known DIR|none]";

}  // namespace

int cmd_explore(const Args& args) {
  ExploreOptions options;
  if (const auto exit =
          bad_input_exit("explore", kUsage, [&] { options = parse_explore_options(args); }))
    return *exit;
  ExploreResult result;
  try {
    RenderingOracle oracle;
    result = explore(options, oracle, stderr);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glconform explore: %s\n", e.what());
    return 1;
  }
  std::string report;
  try {
    report = write_explore_report(result, options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glconform explore: report not written: %s\n", e.what());
    return 4;
  }
  std::printf("%sreport: %s\n", explore_summary(result).c_str(), report.c_str());
  for (const Finding& f : result.findings)
    if (f.known.empty()) return 1;
  return result.stats.invalid_scenes > 0 ? 1 : 0;
}

}  // namespace glc
