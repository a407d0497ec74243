// glconform coverage [PATHS...] [--out DIR]: which glLight, glMaterial and glLightModel parameter,
// colour-material mode, enable, mode, syntactic form and boundary value each case reaches
// (harness/coverage/, docs/coverage.md). Exit 0 when every row is reached, 1 when one is not, 2
// bad input (nothing written), 4 a file could not be written.
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "harness/backends/catalog.h"
#include "harness/case/case_files.h"
#include "harness/cli/bad_input.h"
#include "harness/cli/cli.h"
#include "harness/cli/coverage_options.h"
#include "harness/coverage/coverage_table.h"
#include "harness/image/atomic_file.h"

namespace glc {
namespace {

constexpr const char* kUsage =
    "usage: glconform coverage [PATHS...] [--out DIR] [--cases-root DIR]";
constexpr int kFileNotWrittenExit = 4;

}  // namespace

int cmd_coverage(const Args& args) {
  CoverageOptions options;
  std::vector<LoadedCase> loaded;
  std::vector<std::pair<std::string, CoverageCounts>> counts;
  if (const auto exit = bad_input_exit("coverage", kUsage, [&] {
        options = parse_coverage_options(args);
        const std::vector<std::string> files = discover_case_files(options.paths);
        if (files.empty()) throw std::invalid_argument("no case file found");
        for (const std::string& f : files) {
          loaded.push_back(load_case(f, options.cases_root, backend_vocabulary()));
          counts.emplace_back(loaded.back().name, count_case(loaded.back()));
        }
      }))
    return *exit;
  for (const LoadedCase& c : loaded) print_warnings(c.warnings);
  const CoverageTable table = tabulate(counts);
  std::fputs(coverage_text(table).c_str(), stdout);
  if (!options.out_dir.empty()) {
    try {
      write_file_atomically(options.out_dir + "/coverage.md", coverage_markdown(table));
      write_file_atomically(options.out_dir + "/coverage.json", coverage_json(table));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "glconform coverage: %s\n", e.what());
      return kFileNotWrittenExit;
    }
  }
  return table.unreached() ? 1 : 0;
}

}  // namespace glc
