#include "harness/suite/runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <set>
#include <thread>

#include "harness/report/progress.h"
#include "harness/suite/case_runner.h"
#include "harness/text/utc_time.h"

namespace glc {
namespace {

std::string worst_status(const std::vector<ComparisonRecord>& records) {
  const ComparisonRecord* worst = nullptr;
  for (const ComparisonRecord& r : records)
    if (!worst || severity(r.status) > severity(worst->status)) worst = &r;
  return worst ? status_name(worst->status) : "empty";
}

// Results arrive out of order under -j; reports list them in plan order.
class Collector {
 public:
  Collector(const std::vector<PlannedCase>& plan, const RunnerOptions& options)
      : options_(options),
        per_case_(plan.size()),
        progress_(static_cast<int>(plan.size()), options.progress, options.terminal) {
    report_.out_dir = options.out_dir;
    report_.command = options.command;
    report_.shard = options.shard;
    report_.selection = options.selection;
    report_.started_utc = utc_now();
    report_.cases_total = static_cast<int>(plan.size());
    publish();  // an empty, incomplete report exists from the start
  }

  void add(std::size_t index, CaseResult result) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<ComparisonRecord>& records = result.records;
    for (const UnwrittenFile& f : result.unwritten) note_unwritten(f);
    for (const ComparisonRecord& r : records)
      if (fails_run(r.status))
        progress_.note(std::string(status_name(r.status)) + ": " + r.case_info.name + ": " +
                       r.pair() + ": " + r.message);
    const std::string name = records.empty() ? "" : records.front().case_info.name;
    const std::string outcome = worst_status(records);
    per_case_[index] = std::move(records);
    ++report_.cases_done;
    // Before the progress line, so a case reported done is in the report, but at most once per
    // kPublishInterval after the first case: each report holds every record so far, so one per
    // case would make a run quadratic in its cases (docs/architecture.md "suite/").
    if (report_.cases_done == 1 || !result.unwritten.empty() ||
        std::chrono::steady_clock::now() - last_publish_ >= kPublishInterval)
      publish();
    progress_.case_done(name, outcome);
  }

  RunReport finish() {
    std::lock_guard<std::mutex> lock(mutex_);
    progress_.finish();
    report_.complete = report_.cases_done == report_.cases_total;
    publish();
    return report_;
  }

  // Once a file of the report could not be written, no case is started: a full disk would
  // refuse every later file too.
  bool stopped() const { return stopped_; }

 private:
  void publish() {
    last_publish_ = std::chrono::steady_clock::now();
    report_.elapsed_seconds = progress_.elapsed_seconds();
    report_.records.clear();
    for (const auto& records : per_case_)
      report_.records.insert(report_.records.end(), records.begin(), records.end());
    std::set<std::string> failed;
    for (const UnwrittenFile& f : try_write_reports(report_, options_.junit)) {
      failed.insert(f.path);
      note_unwritten(f);
      // What this run has not replaced is an earlier run's report: it must not pass for this one.
      std::error_code ignored;
      if (!written_.count(f.path)) std::filesystem::remove(f.path, ignored);
    }
    for (const std::string& path : report_paths())
      if (!failed.count(path)) written_.insert(path);
  }

  std::vector<std::string> report_paths() const {
    const std::filesystem::path dir(options_.out_dir);
    std::vector<std::string> paths = {(dir / "results.json").string(),
                                      (dir / "report.html").string()};
    if (!options_.junit.empty()) paths.push_back(options_.junit);
    return paths;
  }

  // Each file once in the report and on the progress stream, the first with why the run stops.
  void note_unwritten(const UnwrittenFile& f) {
    if (!unwritten_paths_.insert(f.path).second) return;
    report_.unwritten.push_back(f);
    progress_.note("glconform run: " + f.error +
                   (stopped_ ? "" : "; the run stops after the cases in flight"));
    stopped_ = true;
  }

  const RunnerOptions& options_;
  std::mutex mutex_;
  std::vector<std::vector<ComparisonRecord>> per_case_;
  Progress progress_;
  RunReport report_;
  std::atomic<bool> stopped_{false};
  std::set<std::string> unwritten_paths_;
  std::set<std::string> written_;  // report files this run has written at least once
  static constexpr std::chrono::milliseconds kPublishInterval{1000};
  std::chrono::steady_clock::time_point last_publish_{};
};

}  // namespace

RunReport run_suite(const std::vector<PlannedCase>& plan, const RunnerOptions& options) {
  Collector collector(plan, options);
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < plan.size() && !collector.stopped(); i = next++)
      collector.add(i, run_case(plan[i], options.out_dir));
  };
  const int threads = std::max(1, std::min<int>(options.jobs, static_cast<int>(plan.size())));
  std::vector<std::jthread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  pool.clear();  // joins
  return collector.finish();
}

int run_exit_code(const RunReport& report) {
  if (!report.unwritten.empty()) return kReportNotWrittenExit;
  return report.any_run_failure() ? kRunFailExit : kRunPassExit;
}

}  // namespace glc
