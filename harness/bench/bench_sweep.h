// The speed vs accuracy sweep of `glconform bench`: every case x backend timed (timing in
// harness/isolation/: the reference in this process, Mesa in a worker) and compared with the
// double-precision reference of the same shading, the reference itself timed side by side in the
// same run so that speed is reported as a ratio.
#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "harness/backends/backend.h"
#include "harness/case/load_case.h"
#include "harness/compare/compare.h"
#include "harness/isolation/render_case.h"
#include "harness/isolation/timing.h"

namespace glc {

struct BenchOptions {
  std::vector<std::string> cases;       // files or folders; empty: the built-in set (bench_cases.h)
  std::vector<std::string> backends;    // empty: every name of known_backend_names()
  int repeat = 5;                       // timed renders per case x backend, after one warm-up
  std::optional<FramebufferSize> size;  // overrides each case's `size`
  std::string out_dir = "bench";
  std::string cases_root = "cases";  // case names are paths under it without .yaml
  // --sweep: the ground-truth sweep of sweep_run.h instead of the cases; the lists are its
  // SweepOptions (empty: that option's default there).
  bool sweep = false;
  // --features: the reference's cost per enabled feature (feature_cost.h) at --size (its
  // width; default 512).
  bool features = false;
  std::vector<std::string> scenes, shadings, precisions;
  std::vector<int> slices, sizes;
};

struct TimingSummary {
  double median = 0;  // of an even count, the mean of the middle two
  double min = 0;
  double max = 0;
};

// Precondition: `seconds` is not empty.
TimingSummary summarize(std::vector<double> seconds);

struct BenchRow {
  std::string backend;
  std::optional<TimingSummary> timing;   // nullopt when the render failed
  std::optional<RenderFailure> failure;  // set when it failed
  RenderVariant accuracy_reference;      // what it was compared with
  CompareStats accuracy;                 // threshold 1, no edge excuse (Tolerance{1, 0})
  std::string renderer;
};

struct BenchCase {
  std::string name;
  int width = 0;
  int height = 0;
  int repeat = 0;
  std::optional<TimingSummary> reference;  // the double fixed-function reference's timing
  std::vector<BenchRow> rows;              // in the order of the backends asked for
};

// The double reference whose shading `backend` implements, as its catalog row says:
// reference-phong for the Phong backends, else reference; with softpipe's coverage rules for
// osmesa-softpipe, as the suite compares it, so coverage rules are not counted as inaccuracy.
RenderVariant accuracy_reference_for(const std::string& backend);

// Mesa backends are timed in a child process each, the reference backends in this process.
// Progress goes to `progress`, one line per row.
BenchCase bench_case(const LoadedCase& loaded, const BenchOptions& options, std::FILE* progress);

}  // namespace glc
