// glconform diff A.png B.png: the comparer on two files, with idiff's exit codes
// (docs/architecture.md).
#include <cstdio>
#include <exception>
#include <optional>
#include <string>

#include "harness/cli/cli.h"
#include "harness/compare/compare.h"
#include "harness/compare/heatmap.h"
#include "harness/image/png_io.h"
#include "harness/report/stats_text.h"

namespace glc {
namespace {

// idiff's exit codes.
enum Exit { kPass = 0, kWarn = 1, kFail = 2, kSizeMismatch = 3, kFileError = 4 };

struct DiffOptions {
  std::string expected, actual, heatmap, mask;
  // PNG files carry no edge mask, so the edge excuse is off unless asked for; then every pixel
  // is eligible, as in dEQP's position-deviation compare.
  Tolerance tolerance{1, 0};
};

constexpr const char* kUsage =
    "usage: glconform diff A.png B.png [--threshold N] [--edge N] [-o HEAT.png] [--mask MASK.png]";

std::optional<int> parse_count(const std::string& text) {
  try {
    std::size_t used = 0;
    const int v = std::stoi(text, &used);
    if (used == text.size() && v >= 0) return v;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

// Returns an error message, empty when the arguments are good.
std::string parse(const Args& args, DiffOptions& o) {
  std::vector<std::string> files;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool takes_value = a == "--threshold" || a == "--edge" || a == "-o" || a == "--mask";
    if (!takes_value) {
      if (a.starts_with("-")) return "unknown option '" + a + "'";
      files.push_back(a);
      continue;
    }
    if (i + 1 == args.size()) return a + " needs a value";
    const std::string& v = args[++i];
    if (a == "-o") o.heatmap = v;
    if (a == "--mask") o.mask = v;
    if (a == "--threshold" || a == "--edge") {
      const std::optional<int> n = parse_count(v);
      if (!n) return a + " must be a whole number >= 0, got '" + v + "'";
      (a == "--edge" ? o.tolerance.edge : o.tolerance.threshold) = *n;
    }
  }
  if (files.size() != 2) return "expected two image files, got " + std::to_string(files.size());
  o.expected = files[0];
  o.actual = files[1];
  return {};
}

int exit_code(Verdict v) {
  switch (v) {
    case Verdict::pass:
      return kPass;
    case Verdict::warn:
      return kWarn;
    case Verdict::fail:
      return kFail;
    case Verdict::size_mismatch:
      return kSizeMismatch;
  }
  return kFail;
}

}  // namespace

int cmd_diff(const Args& args) {
  DiffOptions o;
  if (const std::string error = parse(args, o); !error.empty()) {
    std::fprintf(stderr, "glconform diff: %s\n%s\n", error.c_str(), kUsage);
    return kFileError;
  }
  Image expected, actual;
  try {
    expected = read_png(o.expected);
    actual = read_png(o.actual);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glconform diff: %s\n", e.what());
    return kFileError;
  }
  const CompareResult r = compare(expected, actual, o.tolerance);
  std::printf("Comparing \"%s\" and \"%s\"\n", o.expected.c_str(), o.actual.c_str());
  if (r.verdict == Verdict::size_mismatch) {
    std::printf("  size mismatch: %dx%d vs %dx%d\nFAILURE\n", expected.width, expected.height,
                actual.width, actual.height);
    return kSizeMismatch;
  }
  std::printf("  %s\n", stats_text(r.stats, o.tolerance).c_str());
  try {
    if (!o.heatmap.empty()) write_png(o.heatmap, heatmap(expected, r));
    if (!o.mask.empty()) write_mask_png(o.mask, r.width, r.height, r.error_mask);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glconform diff: %s\n", e.what());
    return kFileError;
  }
  static const char* const kWords[] = {"PASS", "WARNING (differences only on excused edges)",
                                       "FAILURE"};
  std::printf("%s\n", kWords[exit_code(r.verdict)]);
  return exit_code(r.verdict);
}

}  // namespace glc
