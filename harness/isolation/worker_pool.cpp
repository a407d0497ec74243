#include "harness/isolation/worker_pool.h"

#include <algorithm>
#include <thread>

namespace glc {

std::string WorkerKey::text() const {
  std::string t = program + '\0' + std::to_string(address_space_mib);
  std::vector<std::string> sorted = env;
  std::sort(sorted.begin(), sorted.end());
  for (const std::string& e : sorted) t += '\0' + e;
  return t;
}

WorkerPool& WorkerPool::instance() {
  static WorkerPool pool;
  return pool;
}

WorkerPool::~WorkerPool() {
  clear();
}

std::unique_ptr<WorkerProcess> WorkerPool::take(const WorkerKey& key, std::string& error) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    auto found = idle_.find(key.text());
    if (found != idle_.end() && !found->second.empty()) {
      std::vector<std::unique_ptr<WorkerProcess>>& idle = found->second;
      const std::thread::id self = std::this_thread::get_id();
      auto mine = std::find_if(idle.begin(), idle.end(),
                               [&](const auto& w) { return w->last_thread == self; });
      if (mine == idle.end()) mine = std::prev(idle.end());  // the most recently used
      std::unique_ptr<WorkerProcess> w = std::move(*mine);
      idle.erase(mine);
      return w;
    }
    ++started_;
  }
  return WorkerProcess::start(key.program, key.env, key.address_space_mib, error);
}

int WorkerPool::started() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return started_;
}

void WorkerPool::give_back(const WorkerKey& key, std::unique_ptr<WorkerProcess> worker) {
  if (!worker || !worker->alive() || worker->lowered() || worker->renders() >= kMaxRendersPerWorker)
    return;  // ends here
  const std::lock_guard<std::mutex> lock(mutex_);
  idle_[key.text()].push_back(std::move(worker));
}

void WorkerPool::clear() {
  std::map<std::string, std::vector<std::unique_ptr<WorkerProcess>>> ending;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    ending.swap(idle_);
  }
}  // the workers end here, outside the lock

}  // namespace glc
