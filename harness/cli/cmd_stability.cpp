// glconform stability [CASES...] [--backends A,B|none] [--out FILE] [--cases-root DIR]
//
// Numerical stability at the extremes (docs/stability.md): per case, float against double,
// each Mesa backend against double, and NaN or infinity anywhere in the pipeline. Every case is
// loaded before anything renders, so bad input exits 2 with nothing written. Exit 0 when the
// report is written and every case holds the report's invariants (stability_report.h); 1 when
// one does not, or the file cannot be written.
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "harness/backends/catalog.h"
#include "harness/case/case_files.h"
#include "harness/case/load_case.h"
#include "harness/cli/bad_input.h"
#include "harness/cli/cli.h"
#include "harness/cli/stability_options.h"
#include "harness/report/atomic_file.h"
#include "harness/stability/stability_case.h"
#include "harness/stability/stability_report.h"

namespace glc {
namespace {

constexpr const char* kUsage =
    "usage: glconform stability [CASES...] [--backends A,B|none] [--out FILE] [--cases-root DIR]";

}  // namespace

int cmd_stability(const Args& args) {
  StabilityOptions options;
  std::vector<LoadedCase> loaded;
  if (const auto exit = bad_input_exit("stability", kUsage, [&] {
        options = parse_stability_options(args);
        const std::vector<std::string> files = discover_case_files(options.cases);
        if (files.empty()) throw std::invalid_argument("no case file found");
        for (const std::string& f : files)
          loaded.push_back(load_case(f, options.cases_root, backend_vocabulary()));
      }))
    return *exit;
  for (const LoadedCase& c : loaded) print_warnings(c.warnings);
  try {
    std::vector<StabilityCase> cases;
    int violations = 0;
    for (const LoadedCase& c : loaded) {
      cases.push_back(stability_case(c, options.backends));
      const StabilityCase& s = cases.back();
      std::fprintf(stderr, "stability: %s: float vs double max %d LSB (Phong %d)\n", s.name.c_str(),
                   s.fixed_function.stats.max_difference, s.phong.stats.max_difference);
      for (const std::string& v : stability_violations(s)) {
        std::fprintf(stderr, "stability: invariant: %s\n", v.c_str());
        ++violations;
      }
    }
    write_file_atomically(options.out, stability_report(cases));
    std::printf("report: %s\n", std::filesystem::absolute(options.out).string().c_str());
    return violations ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glconform stability: %s\n", e.what());
    return 1;
  }
}

}  // namespace glc
