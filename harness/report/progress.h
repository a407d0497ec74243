// The line a run prints while it works: cases done of total, elapsed time and ETA. On a terminal
// it rewrites one line in place; otherwise (CI logs, pipes) it prints one plain line per case.
// Not thread-safe: the runner calls it under its lock.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace glc {

class Progress {
 public:
  Progress(int total, std::FILE* out, bool terminal);

  // One case finished; `outcome` is its worst status name.
  void case_done(const std::string& name, const std::string& outcome);
  // A line that must stay in the log (a failure), printed above the progress line.
  void note(const std::string& line);
  void finish();

  double elapsed_seconds() const;
  // The progress text after `done` cases, e.g. "[ 3/10] 30% elapsed 0:02 ETA 0:05".
  static std::string line(int done, int total, double elapsed_seconds);

 private:
  int total_;
  int done_ = 0;
  std::FILE* out_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace glc
