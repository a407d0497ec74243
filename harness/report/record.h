// What a run produced, as plain data every report writer reads (JSON, JUnit, HTML, terminal).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "harness/compare/compare.h"
#include "harness/compare/probes.h"
#include "harness/report/status.h"

namespace glc {

// The case a record belongs to, with what makes its numbers traceable: the file, its tags and
// the features (with spec sections) its Scene uses.
struct CaseInfo {
  std::string name;  // e.g. spot/edge_of_cone
  std::string path;  // the case file as given on the command line or found under cases/
  std::string description;
  std::vector<std::string> tags;      // folder name first
  std::vector<std::string> features;  // feature_labels() of the Scene
  int probes = 0;                     // hand-derived probes the case carries (expect.probes)
  std::string folder() const;         // the part of name before the last '/', or "cases"
};

// One rendered image: which variant, what GL said it was, how long it took, where it is.
struct RenderInfo {
  std::string variant;  // backend name, with the coverage profile when it is not llvmpipe
  std::string renderer;
  std::string version;
  double seconds = 0;
  std::string image;    // PNG path relative to the report directory; empty without an image
  std::string failure;  // why no image was produced
};

// One of the case's hand-derived probes (expect.probes) checked on one side's image.
struct ProbeRecord {
  std::string variant;  // the side's variant label
  PixelProbe probe;
  ProbeOutcome outcome;

  // piglit's wording on one line: "probe at (96, 64) on osmesa: expected (255, 163, 61),
  // observed (255, 160, 61), 3 LSB over a tolerance of 1; why: 0.04 + 0.6 = 0.64 -> 163".
  std::string text() const;
};

// One member of the built-in state probe (docs/builtin-state.md) over a case's draws.
struct BuiltinMemberRecord {
  std::string member;         // "gl_LightSource[0].halfVector"
  int checked = 0;            // draws where the spec derives it
  int undefined = 0;          // draws where it does not
  int mismatches = 0;         // unexplained
  int known = 0;              // predicted by a recorded Mesa deviation
  long long max_ulps = 0;     // the largest distance to the spec's value, in floats
  double max_bound_used = 0;  // where it matched: the largest share of its bound used
};

// The built-in state probe of one case: the GL's built-in uniforms at every draw against the
// spec's values (harness/builtins/). Each line names the member, the draw, both values and the
// bound.
struct BuiltinStateRecord {
  int members = 0;
  int draws = 0;
  int checked = 0;
  int matched = 0;
  int undefined = 0;
  std::vector<std::string> mismatches{};
  std::vector<std::string> known{};
  std::vector<std::string> stale{};  // recorded deviations the GL did not show
  std::vector<BuiltinMemberRecord> per_member{};
};

struct ComparisonRecord {
  CaseInfo case_info;
  Tolerance tolerance;
  Status status = Status::skip;
  std::string message;    // one line: statistics, the failure, or the deviation's reason
  bool compared = false;  // false when a render failed or the sizes differ
  CompareStats stats;
  RenderInfo expected;
  RenderInfo actual;
  double compare_seconds = 0;
  std::string heatmap;  // PNG paths relative to the report directory
  std::string error_mask;
  std::string deviation_reason;  // set when the case records a known deviation for `actual`
  std::string deviation_evidence;
  std::vector<ProbeRecord> probes;                  // every probe on each side that has an image
  std::optional<BuiltinStateRecord> builtin_state;  // the record of the built-in state probe

  std::string pair() const { return expected.variant + " vs " + actual.variant; }
};

// A file of the report (results.json, report.html, the JUnit file, an image) that could not be
// written, and why: the error names the file and the OS error.
struct UnwrittenFile {
  std::string path;
  std::string error;
};

// Which slice of the suite a run covered (`glconform run --shard I/N`; a whole run is 1/1).
struct ShardInfo {
  int index = 1;  // 1-based
  int count = 1;
};

// One shard's report a merged report was made from (`glconform merge`).
struct MergedShard {
  std::string dir{};  // the shard's report folder, as given to merge
  ShardInfo shard{};
  std::string command{};
  std::string started_utc{};
  double elapsed_seconds = 0;
  int cases = 0;  // cases_done of the shard
};

// What a run selected (`glconform run PATHS --cases-root DIR --backends A,B --filter RE`), as
// typed, so `glconform merge` can refuse shards of different selections.
struct SelectionInfo {
  std::vector<std::string> paths{};
  std::string cases_root{};
  std::vector<std::string> backends{};  // empty: every backend
  std::string filter{};                 // empty: no filter

  bool operator==(const SelectionInfo&) const = default;
};

struct RunReport {
  std::string out_dir;      // where report.html and results.json live
  std::string command;      // the command line, for reproduction
  std::string headline;     // shown above everything when set, e.g. a student's score
  std::string started_utc;  // ISO 8601
  bool complete = false;    // false while running, and in a report left by an interrupted run
  int cases_total = 0;
  int cases_done = 0;
  double elapsed_seconds = 0;
  std::vector<ComparisonRecord> records;
  std::vector<UnwrittenFile> unwritten;      // each file at most once
  std::optional<ShardInfo> shard{};          // set by `glconform run`, unset in a merged report
  std::vector<MergedShard> merged_shards{};  // set by `glconform merge`, in shard order
  std::optional<SelectionInfo> selection{};  // set by `glconform run`, kept by merge

  // A fail, timeout, crash or unexpected pass, or a file of the report not written.
  bool any_run_failure() const;
};

}  // namespace glc
