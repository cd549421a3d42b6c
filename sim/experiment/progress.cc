#include "sim/experiment/progress.h"

#include <fmt/format.h>
#include <unistd.h>

namespace ropras3::sim::experiment {

std::string format_duration(double s) {
  if (s < 0 || s != s) return "?";
  const long t = long(s + 0.5);
  if (t >= 3600) return fmt::format("{}h{:02}m", t / 3600, (t / 60) % 60);
  if (t >= 60) return fmt::format("{}m{:02}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

Progress::Progress(int total, int already_done, std::FILE* out)
    : Progress(total, already_done, out, ::isatty(::fileno(out)) != 0) {}

Progress::Progress(int total, int already_done, std::FILE* out, bool tty)
    : total_(total),
      done_(already_done),
      started_from_(already_done),
      out_(out),
      tty_(tty),
      start_(std::chrono::steady_clock::now()) {
  if (already_done > 0)
    std::fprintf(out_, "resuming: %d of %d episodes already in the results file\n", already_done,
                 total);
  if (tty_) draw();
}

void Progress::planned(int episode, int plans, int steps) {
  std::lock_guard lock(mutex_);
  running_[episode] = {plans, steps};
  if (!tty_) return;  // a log gets one line per episode, not one per planning call
  // A planning call can take a millisecond: redraw at most 10 times a second.
  if (std::chrono::steady_clock::now() - last_draw_ < std::chrono::milliseconds(100)) return;
  draw();
}

void Progress::episode_done(int episode, bool success, double reward) {
  std::lock_guard lock(mutex_);
  running_.erase(episode);
  ++done_;
  successes_ += success ? 1 : 0;
  reward_sum_ += reward;
  draw();
}

// "episode 3: 14 plans, 120 steps" for one or two episodes, else their totals.
std::string Progress::in_flight() const {
  if (running_.empty()) return "";
  if (running_.size() <= 2) {
    std::string out;
    for (const auto& [k, ps] : running_)
      out += fmt::format("{}episode {}: {} plans, {} steps", out.empty() ? "" : "; ", k, ps.first,
                         ps.second);
    return out;
  }
  int plans = 0, steps = 0;
  for (const auto& [k, ps] : running_) plans += ps.first, steps += ps.second;
  return fmt::format("{} episodes running: {} plans, {} steps", running_.size(), plans, steps);
}

void Progress::draw() {
  last_draw_ = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(last_draw_ - start_).count();
  const int ran = done_ - started_from_;
  const double left = ran > 0 ? elapsed / ran * (total_ - done_) : -1;
  const int width = 24;
  const int filled = total_ > 0 ? done_ * width / total_ : width;
  const std::string bar =
      std::string(std::size_t(filled), '#') + std::string(std::size_t(width - filled), '.');
  const std::string stats = ran > 0 ? fmt::format("success {:.0f}% of {}  mean reward {:.1f}",
                                                  100.0 * successes_ / ran, ran, reward_sum_ / ran)
                                    : std::string("running…");
  std::string line =
      fmt::format("[{}] {}/{} episodes  {}  elapsed {}  left {}", bar, done_, total_, stats,
                  format_duration(elapsed), left >= 0 ? format_duration(left) : std::string("?"));
  if (tty_) {
    if (const std::string f = in_flight(); !f.empty()) line += "  (" + f + ")";
    std::fprintf(out_, "\r%s\033[K", line.c_str());
  } else {
    std::fprintf(out_, "%s\n", line.c_str());
  }
  std::fflush(out_);
}

void Progress::finish() {
  std::lock_guard lock(mutex_);
  if (tty_) std::fputc('\n', out_);
  std::fflush(out_);
}

}  // namespace ropras3::sim::experiment
