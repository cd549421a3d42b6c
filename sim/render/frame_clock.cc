#include "sim/render/frame_clock.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ropras3::sim::render {

FrameClock::FrameClock(double fps, double start_time) : fps_(fps), start_(start_time) {
  if (!(fps > 0 && fps <= 1000))
    throw std::invalid_argument("frame rate must be in (0, 1000] frames per second, got " +
                                std::to_string(fps));
}

bool FrameClock::due(double t) {
  // Frame times are start + k / fps computed from the index, so no rounding error
  // accumulates; the tolerance absorbs timesteps that do not divide the period exactly.
  const double frame_time = start_ + double(next_) / fps_;
  if (t + 1e-9 < frame_time) return false;
  next_ = std::max(next_ + 1, long(std::floor((t - start_) * fps_ + 1e-6)) + 1);
  ++frames_;
  return true;
}

}  // namespace ropras3::sim::render
