// A one-line progress bar for long runs: episodes done, success so far, time left. Redraws in
// place on a terminal; on a pipe or file (cluster logs) it prints a plain line per episode.
#pragma once

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace ropras3::sim::experiment {

class Progress {
 public:
  Progress(int total, int already_done, std::FILE* out = stderr);
  // One more episode finished (success or not).
  void episode_done(bool success, double reward);
  void finish();

 private:
  void draw();
  int total_, done_, started_from_, successes_ = 0;
  double reward_sum_ = 0;
  std::FILE* out_;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

std::string format_duration(double seconds);

}  // namespace ropras3::sim::experiment
