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

// Seconds of the steady (monotonic wall) clock: a vDSO read of about 70 ns here.
inline double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A moment in the calling thread's CPU time, checked cheaply. The thread CPU clock is a system
// call of 1-3 µs on this VM, too dear to read every few iterations of an RRT-Connect search;
// the steady clock is not. A thread's CPU time never runs faster than wall time, so the
// deadline cannot have passed before the wall time at which the CPU time left would be spent
// with the thread running all along: passed() reads the steady clock until then, and only then
// the CPU clock (if CPU time is left, because the thread was kept waiting, it moves that wall
// time on by what is left). Under no load that is one CPU-clock reading per deadline.
//
// Meaningful on the thread that made it only. A default Deadline is none: never passed.
class Deadline {
 public:
  Deadline() = default;
  // `seconds` of this thread's CPU time from now (<= 0: already passed).
  static Deadline after(double seconds) {
    return at(thread_cpu_seconds() + seconds, steady_seconds() + seconds);
  }
  // At thread CPU time `cpu` (thread_cpu_seconds()), which cannot be reached before the steady
  // time `wall` (any wall time by which the thread could at most have run that long).
  static Deadline at(double cpu, double wall) {
    Deadline d;
    d.cpu_ = cpu;
    d.wall_ = wall;
    d.set_ = true;
    return d;
  }
  bool set() const { return set_; }
  double cpu() const { return cpu_; }
  // Whether the thread's CPU time has reached the deadline (false when none is set). Once true,
  // stays true without reading a clock.
  bool passed() {
    if (!set_) return false;
    if (passed_) return true;
    const double wall = steady_seconds();
    if (wall < wall_) return false;
    const double left = cpu_ - thread_cpu_seconds();
    if (left <= 0) return passed_ = true;
    wall_ = wall + left;
    return false;
  }

 private:
  double cpu_ = 0;   // thread_cpu_seconds() at the deadline
  double wall_ = 0;  // steady_seconds() before which cpu_ cannot have been reached
  bool set_ = false;
  bool passed_ = false;
};

class PlanClock {
 public:
  PlanClock() : cpu0_(thread_cpu_seconds()), wall0_(std::chrono::steady_clock::now()) {}
  // The moment `seconds` of CPU time after construction.
  Deadline after(double seconds) const {
    return Deadline::at(cpu0_ + seconds,
                        std::chrono::duration<double>(wall0_.time_since_epoch()).count() + seconds);
  }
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
