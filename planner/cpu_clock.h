// PlanClock: how planning time is measured. The budget of a planning call is the planning
// thread's CPU time (CLOCK_THREAD_CPUTIME_ID), not wall time: on a shared machine another
// process taking the core slows the planner's wall clock but not the work it is allowed to do,
// so the same budget buys about the same number of simulations under load. Wall time is kept
// beside it for the record.
#pragma once

#include <time.h>

#include <chrono>

namespace ropras3::planner {

// CPU seconds this thread has run (POSIX thread CPU clock; a system call of well under a
// microsecond, cheap beside one simulation).
inline double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

class PlanClock {
 public:
  PlanClock() : cpu0_(thread_cpu_seconds()), wall0_(std::chrono::steady_clock::now()) {}
  // CPU seconds of this thread since construction (what budgets are measured in).
  double cpu() const { return thread_cpu_seconds() - cpu0_; }
  double wall() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  }

 private:
  double cpu0_;
  std::chrono::steady_clock::time_point wall0_;
};

}  // namespace ropras3::planner
