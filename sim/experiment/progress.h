// A one-line progress bar for long runs: episodes done, success so far, time left, and the
// episodes in flight (planning calls and steps so far), so a long episode shows it moves.
// On a terminal it redraws in place, at every planning call (at most 10 times a second); on a
// pipe or file (cluster logs) it prints one plain line per finished episode and nothing in
// between, so a log holds no carriage returns.
#pragma once

#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>

namespace ropras3::sim::experiment {

class Progress {
 public:
  // `tty`: redraw in place; by default, whether `out` is a terminal.
  Progress(int total, int already_done, std::FILE* out = stderr);
  Progress(int total, int already_done, std::FILE* out, bool tty);
  // Episode `episode` (running) has made `plans` planning calls in `steps` steps so far.
  void planned(int episode, int plans, int steps);
  // Episode `episode` finished (success or not).
  void episode_done(int episode, bool success, double reward);
  void finish();

 private:
  void draw();
  std::string in_flight() const;
  int total_, done_, started_from_, successes_ = 0;
  double reward_sum_ = 0;
  std::FILE* out_;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::map<int, std::pair<int, int>> running_;  // episode -> (planning calls, steps)
  std::mutex mutex_;
};

std::string format_duration(double seconds);

}  // namespace ropras3::sim::experiment
