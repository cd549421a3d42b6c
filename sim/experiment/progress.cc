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
    : total_(total),
      done_(already_done),
      started_from_(already_done),
      out_(out),
      tty_(::isatty(::fileno(out)) != 0),
      start_(std::chrono::steady_clock::now()) {
  if (already_done > 0)
    std::fprintf(out_, "resuming: %d of %d episodes already in the results file\n", already_done,
                 total);
  if (tty_) draw();
}

void Progress::episode_done(bool success, double reward) {
  std::lock_guard lock(mutex_);
  ++done_;
  successes_ += success ? 1 : 0;
  reward_sum_ += reward;
  draw();
}

void Progress::draw() {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int ran = done_ - started_from_;
  const double left = ran > 0 ? elapsed / ran * (total_ - done_) : -1;
  const int width = 24;
  const int filled = total_ > 0 ? done_ * width / total_ : width;
  const std::string bar =
      std::string(std::size_t(filled), '#') + std::string(std::size_t(width - filled), '.');
  const std::string stats = ran > 0 ? fmt::format("success {:.0f}% of {}  mean reward {:.1f}",
                                                  100.0 * successes_ / ran, ran, reward_sum_ / ran)
                                    : std::string("running…");
  const std::string line =
      fmt::format("[{}] {}/{} episodes  {}  elapsed {}  left {}", bar, done_, total_, stats,
                  format_duration(elapsed), left >= 0 ? format_duration(left) : std::string("?"));
  if (tty_)
    std::fprintf(out_, "\r%s\033[K", line.c_str());
  else
    std::fprintf(out_, "%s\n", line.c_str());
  std::fflush(out_);
}

void Progress::finish() {
  std::lock_guard lock(mutex_);
  if (tty_) std::fputc('\n', out_);
  std::fflush(out_);
}

}  // namespace ropras3::sim::experiment
