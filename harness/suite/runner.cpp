#include "harness/suite/runner.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <mutex>
#include <thread>

#include "harness/report/atomic_file.h"
#include "harness/report/html_report.h"
#include "harness/report/json_report.h"
#include "harness/report/junit_report.h"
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
    report_.started_utc = utc_now();
    report_.cases_total = static_cast<int>(plan.size());
    publish();  // an empty, incomplete report exists from the start
  }

  void add(std::size_t index, std::vector<ComparisonRecord> records) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const ComparisonRecord& r : records)
      if (fails_run(r.status))
        progress_.note(std::string(status_name(r.status)) + ": " + r.case_info.name + ": " +
                       r.pair() + ": " + r.message);
    const std::string name = records.empty() ? "" : records.front().case_info.name;
    const std::string outcome = worst_status(records);
    per_case_[index] = std::move(records);
    ++report_.cases_done;
    publish();  // before the progress line, so a case reported done is in the report
    progress_.case_done(name, outcome);
  }

  RunReport finish() {
    std::lock_guard<std::mutex> lock(mutex_);
    progress_.finish();
    report_.complete = true;
    publish();
    return report_;
  }

 private:
  void publish() {
    report_.elapsed_seconds = progress_.elapsed_seconds();
    report_.records.clear();
    for (const auto& records : per_case_)
      report_.records.insert(report_.records.end(), records.begin(), records.end());
    try {
      write_reports(report_, options_.junit);
    } catch (const std::exception& e) {
      progress_.note(std::string("glconform run: report not written: ") + e.what());
    }
  }

  const RunnerOptions& options_;
  std::mutex mutex_;
  std::vector<std::vector<ComparisonRecord>> per_case_;
  Progress progress_;
  RunReport report_;
};

}  // namespace

RunReport run_suite(const std::vector<PlannedCase>& plan, const RunnerOptions& options) {
  Collector collector(plan, options);
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < plan.size(); i = next++)
      collector.add(i, run_case(plan[i], options.out_dir));
  };
  const int threads = std::max(1, std::min<int>(options.jobs, static_cast<int>(plan.size())));
  std::vector<std::jthread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  pool.clear();  // joins
  return collector.finish();
}

}  // namespace glc
