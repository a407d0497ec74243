#include "harness/isolation/job_slots.h"

namespace glc {
namespace {

thread_local JobSlots::Seat* current_seat = nullptr;

}  // namespace

JobSlots::Seat::Seat(JobSlots& slots) : slots_(slots), outer_(current_seat) {
  slots_.acquire();
  current_seat = this;
}

JobSlots::Seat::~Seat() {
  if (background_) step_back();
  if (holding_) slots_.release();
  current_seat = outer_;
}

bool JobSlots::step_aside() {
  Seat* seat = current_seat;
  if (seat == nullptr || !seat->holding_ || seat->background_) return false;
  JobSlots& s = seat->slots_;
  {
    const std::lock_guard<std::mutex> lock(s.mutex_);
    if (s.background_ >= kBackgroundRenders) return false;
    ++s.background_;
  }
  seat->background_ = true;
  seat->holding_ = false;
  s.release();
  return true;
}

void JobSlots::step_back() {
  Seat* seat = current_seat;
  if (seat == nullptr || !seat->background_) return;
  JobSlots& s = seat->slots_;
  {
    const std::lock_guard<std::mutex> lock(s.mutex_);
    --s.background_;
  }
  seat->background_ = false;
  s.acquire();
  seat->holding_ = true;
}

void JobSlots::acquire() {
  std::unique_lock<std::mutex> lock(mutex_);
  freed_.wait(lock, [&] { return free_ > 0; });
  --free_;
}

void JobSlots::release() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++free_;
  }
  freed_.notify_one();
}

}  // namespace glc
