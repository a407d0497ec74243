// Goldens (docs/architecture.md "Goldens"): the reference's images of every case, kept under
// goldens/ and compared exactly. goldens/<case>.png comes from `reference`;
// goldens/<case>.phong.png from `reference-phong` where the case is lit (per-fragment shading has
// nothing to add to an unlit case; a flat-shaded one is lit per fragment too, its colour varyings
// flat). No GL is involved, so the check runs where Mesa is absent.
#pragma once

#include <string>
#include <vector>

#include "harness/case/load_case.h"
#include "harness/compare/compare.h"

namespace glc {

struct GoldenTarget {
  std::string case_name;
  std::string backend;  // reference or reference-phong
  std::string path;     // the golden PNG
};

enum class GoldenState { same, differs, missing, unreadable };

struct GoldenCheck {
  GoldenTarget target;
  GoldenState state = GoldenState::same;
  std::string detail;  // what differs, or why the golden cannot be read
  Image rendered;      // what the golden should be
  // The case's hand-derived probes (expect.probes) that the render fails, as ProbeRecord::text
  // words them: a golden matching a wrong render must not pass, nor be written.
  std::vector<std::string> failing_probes;
};

std::vector<GoldenTarget> golden_targets(const LoadedCase& loaded, const std::string& goldens_dir);

// Renders the target, checks the case's probes on it, and compares it with the file, every pixel
// exactly.
GoldenCheck check_golden(const LoadedCase& loaded, const GoldenTarget& target);

}  // namespace glc
