// Decides which physics sub-steps become video frames: one frame every 1/fps seconds of
// simulated time, whatever the control rate, so motion looks smooth and plays in real time.
#pragma once

namespace ropras3::sim::render {

class FrameClock {
 public:
  // Throws std::invalid_argument unless 0 < fps ≤ 1000.
  explicit FrameClock(double fps, double start_time = 0.0);

  // Whether a frame should be captured at simulated time `t` (called once per sub-step with
  // non-decreasing t). The first call captures; then frame k is due once t reaches
  // start + k / fps. When a sub-step is longer than a frame period, one frame is taken and
  // the missed ones are skipped, not repeated.
  bool due(double t);

  int frames() const { return frames_; }
  double fps() const { return fps_; }
  double period() const { return 1.0 / fps_; }

 private:
  double fps_;
  double start_;
  long next_ = 0;  // index of the next frame to capture
  int frames_ = 0;
};

}  // namespace ropras3::sim::render
