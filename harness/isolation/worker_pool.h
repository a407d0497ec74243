// The persistent workers of this process (docs/workers.md): one per driver environment and job
// slot, started on first need, handed one render at a time, and ended after a crash, a timeout,
// a failure of the worker itself, a render at lowered priority or kMaxRendersPerWorker renders;
// the next render then starts a fresh one. A thread gets back the worker it used last when that
// one is idle, so a grading thread's items (one student's shaders) go to the worker that has
// already compiled them.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "harness/isolation/worker_process.h"

namespace glc {

// A worker is retired after this many renders, so what Mesa keeps per process cannot grow
// without bound over a long run.
inline constexpr int kMaxRendersPerWorker = 1000;

// What makes two workers interchangeable: the program, its whole environment (GALLIUM_DRIVER,
// LIBGL_ALWAYS_SOFTWARE, ASAN_OPTIONS...) and its address-space bound.
struct WorkerKey {
  std::string program;
  std::vector<std::string> env;
  long address_space_mib = 0;

  std::string text() const;  // one string that differs whenever the key does
};

class WorkerPool {
 public:
  static WorkerPool& instance();
  ~WorkerPool();

  // An idle worker of `key` (this thread's last one first), or a new one; nullptr and `error`
  // when none can be started.
  std::unique_ptr<WorkerProcess> take(const WorkerKey& key, std::string& error);
  // Back to the idle workers after an answered render, if it may serve again; else it ends.
  void give_back(const WorkerKey& key, std::unique_ptr<WorkerProcess> worker);
  // Ends every idle worker (tests; a worker in use ends when it is given back).
  void clear();
  // How many workers this pool has started so far (a restart counts).
  int started() const;

 private:
  mutable std::mutex mutex_;
  int started_ = 0;
  std::map<std::string, std::vector<std::unique_ptr<WorkerProcess>>> idle_;
};

}  // namespace glc
