#include "harness/suite/merge_shards.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "harness/report/report_files.h"
#include "harness/report/results_reader.h"
#include "harness/suite/merge_images.h"
#include "harness/suite/runner.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

std::string shard_text(const ShardInfo& s) {
  return std::to_string(s.index) + "/" + std::to_string(s.count);
}

std::string shard_text(const ShardReport& s) {
  return s.dir + " (shard " + shard_text(*s.report.shard) + ")";
}

fs::path results_path(const std::string& dir) {
  return fs::path(dir) / "results.json";
}

bool same_folder(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::equivalent(a, b, ec)) return true;
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec) && !ec;
}

std::string joined(const std::vector<std::string>& texts) {
  std::string out;
  for (const std::string& t : texts) out += (out.empty() ? "" : ",") + t;
  return out;
}

std::string selection_text(const std::optional<SelectionInfo>& s) {
  if (!s) return "(no selection recorded)";
  return "[" + joined(s->paths) + " --cases-root " + s->cases_root +
         (s->backends.empty() ? "" : " --backends " + joined(s->backends)) +
         (s->filter.empty() ? "" : " --filter " + s->filter) + "]";
}

// Every shard of one split, each once, all of the same selection.
void check_split(const std::vector<ShardReport>& shards) {
  for (const ShardReport& s : shards)
    if (!s.report.shard)
      throw std::invalid_argument(
          results_path(s.dir).string() +
          " records no shard: it was not written by `glconform run` (a merged report, a grade "
          "report, or an older glconform); merge takes the --out folders of `glconform run "
          "--shard I/N`");
  const ShardReport& first = shards.front();
  std::map<int, const ShardReport*> by_index;
  for (const ShardReport& s : shards) {
    if (s.report.shard->count != first.report.shard->count)
      throw std::invalid_argument(shard_text(first) + " and " + shard_text(s) +
                                  " come from different splits; every shard must come from the "
                                  "same --shard I/N");
    const auto [it, added] = by_index.emplace(s.report.shard->index, &s);
    if (!added)
      throw std::invalid_argument("shard " + shard_text(*s.report.shard) +
                                  " is given twice: " + it->second->dir + " and " + s.dir);
  }
  for (const ShardReport& s : shards)
    if (s.report.selection != first.report.selection)
      throw std::invalid_argument(
          shard_text(first) + " and " + shard_text(s) +
          " ran different selections (the case paths, --cases-root, --backends or --filter "
          "differ): " +
          selection_text(first.report.selection) + " against " +
          selection_text(s.report.selection) + "; every shard must run the same command");
  const int count = first.report.shard->count;
  std::vector<std::string> missing;
  for (int i = 1; i <= count; ++i)
    if (!by_index.count(i)) missing.push_back(shard_text(ShardInfo{i, count}));
  if (missing.empty()) return;
  std::string list;
  for (const std::string& m : missing) list += (list.empty() ? "" : ", ") + m;
  throw std::invalid_argument(
      (missing.size() == 1 ? "shard " + list + " is" : "shards " + list + " are") +
      std::string(" missing; merge needs the folder of every shard of ") + std::to_string(count));
}

void check_contents(const ShardReport& s, bool allow_incomplete) {
  const RunReport& r = s.report;
  if (!r.complete && !allow_incomplete)
    throw std::invalid_argument(shard_text(s) + " is incomplete: " + std::to_string(r.cases_done) +
                                " of " + std::to_string(r.cases_total) +
                                " cases done (the run was interrupted or could not write its "
                                "report); rerun that shard, or merge with --allow-incomplete");
  for (const std::string& image : report_images(r)) {
    if (!inside_report(image))
      throw std::invalid_argument(results_path(s.dir).string() + " names the image '" + image +
                                  "', which is not a path inside its folder");
    std::error_code ec;
    const fs::path file = fs::path(s.dir) / image;
    if (!fs::is_regular_file(file, ec))
      throw std::invalid_argument(file.string() + " is missing, and " +
                                  results_path(s.dir).string() + " names it");
  }
}

}  // namespace

std::vector<ShardReport> read_shards(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw std::invalid_argument("no shard folders given");
  std::vector<ShardReport> shards;
  for (const std::string& dir : dirs) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
      throw std::invalid_argument(dir +
                                  ": no such folder; expected the --out folder of a "
                                  "`glconform run --shard I/N`");
    if (!fs::exists(results_path(dir), ec))
      throw std::invalid_argument(dir +
                                  ": no results.json; expected the --out folder of a "
                                  "`glconform run --shard I/N`");
    shards.push_back({dir, read_results_json(results_path(dir).string())});
  }
  return shards;
}

void check_shards(const std::vector<ShardReport>& shards, const MergeOptions& options) {
  if (options.out_dir.empty()) throw std::invalid_argument("--out DIR is required");
  check_split(shards);
  std::map<std::string, const ShardReport*> shard_of_case;
  for (const ShardReport& s : shards) {
    if (same_folder(s.dir, options.out_dir))
      throw std::invalid_argument("--out " + options.out_dir + " is the folder of " +
                                  shard_text(s) + "; write the merged report elsewhere");
    check_contents(s, options.allow_incomplete);
    for (const ComparisonRecord& r : s.report.records) {
      const auto [it, added] = shard_of_case.emplace(r.case_info.name, &s);
      if (!added && it->second != &s)
        throw std::invalid_argument("case " + r.case_info.name + " is in both " +
                                    shard_text(*it->second) + " and " + shard_text(s));
    }
  }
}

RunReport merge_reports(const std::vector<ShardReport>& shards, const MergeOptions& options) {
  std::vector<const ShardReport*> ordered;
  for (const ShardReport& s : shards) ordered.push_back(&s);
  std::sort(ordered.begin(), ordered.end(), [](const ShardReport* a, const ShardReport* b) {
    return a->report.shard->index < b->report.shard->index;
  });
  RunReport merged;
  merged.out_dir = options.out_dir;
  merged.command = options.command;
  merged.complete = true;
  merged.selection = ordered.front()->report.selection;
  for (const ShardReport* s : ordered) {
    const RunReport& r = s->report;
    if (merged.started_utc.empty() || r.started_utc < merged.started_utc)
      merged.started_utc = r.started_utc;
    merged.complete = merged.complete && r.complete;
    merged.cases_total += r.cases_total;
    merged.cases_done += r.cases_done;
    merged.elapsed_seconds += r.elapsed_seconds;
    merged.records.insert(merged.records.end(), r.records.begin(), r.records.end());
    merged.merged_shards.push_back(
        {s->dir, *r.shard, r.command, r.started_utc, r.elapsed_seconds, r.cases_done});
  }
  // A run lists its cases in the order discover_case_files returns their files (sorted by
  // path); a case's records stay together, in its shard's order.
  std::stable_sort(merged.records.begin(), merged.records.end(),
                   [](const ComparisonRecord& a, const ComparisonRecord& b) {
                     return a.case_info.path < b.case_info.path;
                   });
  return merged;
}

RunReport write_merged(const std::vector<ShardReport>& shards, const MergeOptions& options) {
  RunReport merged = merge_reports(shards, options);
  for (const ShardReport& s : shards)
    for (const std::string& image : report_images(s.report)) {
      const std::string to = (fs::path(options.out_dir) / image).string();
      try {
        place_file((fs::path(s.dir) / image).string(), to);
      } catch (const std::exception& e) {
        merged.unwritten.push_back({to, e.what()});
      }
    }
  for (const UnwrittenFile& f : try_write_reports(merged, options.junit)) {
    merged.unwritten.push_back(f);
    std::error_code ignored;
    fs::remove(f.path, ignored);  // what is there is an earlier report, not this one
  }
  return merged;
}

int merge_exit_code(const RunReport& merged) {
  if (!merged.unwritten.empty()) return kReportNotWrittenExit;
  return merged.any_run_failure() || !merged.complete ? kRunFailExit : kRunPassExit;
}

}  // namespace glc
