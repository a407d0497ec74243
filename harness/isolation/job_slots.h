// The job slots of a run that grades or renders many things at once (docs/workers.md): at most
// `slots` threads work at normal priority. A render still running after its grace period steps
// out of its slot into the background, at the lowest CPU priority, until it ends or its deadline
// kills it; the slot takes the next piece of work. The deadline and the result stay what they
// would have been: a hanging shader still ends as a timeout after the whole time limit, it only
// stops holding a slot while it waits. Threads that do not hold a seat (the suite's) render as
// before.
//
//   JobSlots slots(jobs);                         // threads: jobs + kBackgroundRenders
//   worker thread:  { JobSlots::Seat seat(slots); ...render_isolated(...)...; }
#pragma once

#include <condition_variable>
#include <mutex>

namespace glc {

// A render still running after this many seconds moves to the background (when it holds a seat
// and the background has room).
inline constexpr double kBackgroundGraceSeconds = 1.0;
// At most this many renders wait in the background at once; further slow renders keep their
// slot. Also the number of threads beyond the slots a run may keep.
inline constexpr int kBackgroundRenders = 16;

class JobSlots {
 public:
  explicit JobSlots(int slots) : free_(slots) {}

  // Holds a slot for its lifetime (waiting for one) and makes it this thread's, so a render on
  // this thread can step aside (step_aside, below).
  class Seat {
   public:
    explicit Seat(JobSlots& slots);
    ~Seat();
    Seat(const Seat&) = delete;
    Seat& operator=(const Seat&) = delete;

   private:
    friend class JobSlots;
    JobSlots& slots_;
    bool holding_ = true;
    bool background_ = false;
    Seat* outer_ = nullptr;
  };

  // For a render on this thread that has passed its grace period: gives up this thread's slot
  // and counts the render as a background one; false (nothing changed) when the thread holds no
  // seat or the background is full.
  static bool step_aside();
  // After the render that stepped aside ended: waits for a slot again.
  static void step_back();

 private:
  void acquire();
  void release();

  std::mutex mutex_;
  std::condition_variable freed_;
  int free_ = 0;
  int background_ = 0;
};

}  // namespace glc
