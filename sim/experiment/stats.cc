#include "sim/experiment/stats.h"

#include <algorithm>
#include <cmath>

namespace ropras3::sim::experiment {

Interval wilson_interval(int successes, int n, double z) {
  if (n <= 0) return {0, 1};
  const double p = double(successes) / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace ropras3::sim::experiment
