// `glconform merge`: the reports of the shards of one run (`glconform run --shard I/N`, each in
// its own folder, as CI matrices and job arrays leave them) joined into the report one run of
// the whole selection would have written. Every shard is read and the set checked before
// anything is written, so bad input leaves nothing half-written.
#pragma once

#include <string>
#include <vector>

#include "harness/report/record.h"

namespace glc {

struct ShardReport {
  std::string dir{};   // the shard's report folder, as given
  RunReport report{};  // read from DIR/results.json
};

struct MergeOptions {
  std::vector<std::string> dirs{};  // the shards' report folders
  std::string out_dir{};            // the merged report's folder (required)
  std::string junit{};              // empty: no JUnit file
  bool allow_incomplete = false;    // admit shards whose run was interrupted
  std::string command{};            // recorded in the merged report
};

// DIR/results.json of each folder, in the order given: a CaseError at FILE:LINE:COL for one
// that is not a results.json, std::invalid_argument for a folder that has none.
std::vector<ShardReport> read_shards(const std::vector<std::string>& dirs);

// Refuses, with std::invalid_argument naming the folders and shards concerned, a set that is
// not the shards of one run: a report that records no shard (not made by `glconform run`),
// shards of different counts, a shard given twice or missing, an incomplete shard (unless
// allow_incomplete), a case in two shards, an image outside its shard's folder or missing, or
// an out_dir that is one of the shards.
void check_shards(const std::vector<ShardReport>& shards, const MergeOptions& options);

// The report one run would have made, from checked shards: records in plan order (case files
// sorted as discover_case_files sorts them, each case's records in its shard's order), cases
// and seconds summed, the earliest start, complete when every shard is, and the shards listed
// in merged_shards in shard order.
RunReport merge_reports(const std::vector<ShardReport>& shards, const MergeOptions& options);

// Places every shard's images under out_dir at the paths the records use, then writes
// results.json, report.html and the JUnit file with the writers `run` uses. A file not written
// is listed in the returned report's `unwritten`; a report file not written is removed, so an
// earlier report in out_dir does not pass for this one.
RunReport write_merged(const std::vector<ShardReport>& shards, const MergeOptions& options);

// 0 pass; 1 a fail, timeout, crash or unexpected pass in the merged report, or a merged report
// that is incomplete; 4 a file of the merged report not written.
int merge_exit_code(const RunReport& merged);

}  // namespace glc
