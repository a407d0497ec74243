// `glconform explore` (docs/explore.md): random scenes (generator.h) judged on every pair the
// suite compares (check_pair.h, oracle.h); each disagreement minimized (minimizer.h) and
// triaged by signature (signature.h), with the suite's recorded deviations recognised
// (known_deviations.h). Scenes run on `jobs` threads; each scene's Mesa renders are worker
// processes, as in `glconform run`.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "harness/case/case_writer.h"
#include "harness/explore/check_pair.h"
#include "harness/explore/minimizer.h"
#include "harness/explore/oracle.h"
#include "harness/explore/signature.h"

namespace glc {

struct ExploreOptions {
  std::uint64_t seed = 1;
  double budget_seconds = 600;    // new scenes start until then; minimizing stops then too
  long max_scenes = 0;            // 0: as many as the budget allows
  std::uint64_t first_scene = 0;  // the index of the first scene (to repeat one scene of a run)
  int jobs = 1;
  std::vector<std::string> backends{};  // the actual sides compared; empty: every default one
  std::string out_dir = "explore";
  // Cases whose expect.known_deviations are recognised among the findings; empty: none.
  std::string known_cases = "cases";
  // Disagreements of one pair, kind and feature set (scene/features.h) minimized before the
  // rest are counted towards the signature those minimizations found, unminimized.
  int minimize_per_group = 2;
  MinimizeLimits minimize{};
};

struct Finding {
  Signature signature{};
  std::string known{};            // "CASE (BACKEND): reason" when a recorded deviation
  CaseNode minimized{};           // the minimized case
  CaseNode original{};            // the generated scene it came from
  Disagreement disagreement{};    // on the minimized case
  std::uint64_t scene_index = 0;  // the first scene that showed it
  std::uint64_t scene_seed = 0;
  long hits = 0;                               // scenes showing it (minimized or attributed)
  long minimized_hits = 0;                     // of those, minimized to this signature
  std::vector<std::uint64_t> scene_indices{};  // the first few scenes showing it
  int minimize_tests = 0;
  std::string file{};  // under out_dir, once written
};

struct ExploreStats {
  long scenes = 0;
  long invalid_scenes = 0;  // generated scenes the loader refused (a generator bug)
  std::string first_invalid{};
  // Scenes not judged because the spec leaves their picture open (geometry_rules.h).
  long open_scenes = 0;
  long comparisons = 0;  // scene x pair verdicts, minimizing excluded
  long minimize_comparisons = 0;
  long hits = 0;            // disagreeing verdicts
  long explained_hits = 0;  // of those, explained by modelled deviations (deviation_models.h)
  double seconds = 0;
  std::size_t coverage_reached = 0;
  std::size_t coverage_total = 0;
  std::vector<std::string> coverage_missing{};
};

struct ExploreResult {
  ExploreStats stats{};
  std::vector<Finding> findings{};  // in order of discovery
};

// Runs the exploration; `progress` (may be null) gets a progress line. Writes nothing but its
// scratch files under out_dir/work; explore_report.h writes the findings and the report.
ExploreResult explore(const ExploreOptions& options, Oracle& oracle, std::FILE* progress);

// The scene the run with `seed` generates as scene `index`.
CaseNode explore_scene(std::uint64_t seed, std::uint64_t index);

}  // namespace glc
