// ConfigSpace<D>: the box of robot-centre configurations of dimension D known at compile time
// (2: x, y of one robot; 3: x, y, z; 12: four drones, 3 coordinates each, robot 0 first), with
// the Euclidean metric the planner and its motion checks use.
#pragma once

#include <array>
#include <cmath>
#include <span>

#include "planner/random.h"

namespace ropras3::planner::motion {

template <int D>
struct ConfigSpace {
  static constexpr int kDims = D;
  using Config = std::array<double, D>;
  Config lo{}, hi{};  // where a robot centre can be valid (the bounds less the robot's extent)

  static double sq_distance(const double* a, const double* b) {
    double s = 0;
    for (int i = 0; i < D; ++i) s += (b[i] - a[i]) * (b[i] - a[i]);
    return s;
  }
  static double distance(const double* a, const double* b) { return std::sqrt(sq_distance(a, b)); }
  void sample(Rng& rng, double* out) const {
    for (int i = 0; i < D; ++i) out[i] = rng.uniform(lo[i], hi[i]);
  }
  // out = a moved towards b by at most `range`; true when it reached b.
  static bool steer(const double* a, const double* b, double range, double* out) {
    const double d = distance(a, b);
    if (d <= range) {
      for (int i = 0; i < D; ++i) out[i] = b[i];
      return true;
    }
    const double f = range / d;
    for (int i = 0; i < D; ++i) out[i] = a[i] + (b[i] - a[i]) * f;
    return false;
  }
};

}  // namespace ropras3::planner::motion
