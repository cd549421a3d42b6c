// Interval estimates for the results report: a success rate over n episodes is reported with
// its 95 % Wilson score interval, which (unlike the normal approximation p ± 1.96·sqrt(p(1-p)/n))
// stays inside [0, 1] and keeps its coverage at 0 or n successes and at the 10-30 episodes a
// closed-loop table has.
#pragma once

namespace ropras3::sim::experiment {

struct Interval {
  double lo = 0, hi = 0;
};

// The Wilson score interval for `successes` of `n` trials at normal quantile z (1.96: 95 %).
// n = 0 gives [0, 1].
Interval wilson_interval(int successes, int n, double z = 1.959963984540054);

}  // namespace ropras3::sim::experiment
