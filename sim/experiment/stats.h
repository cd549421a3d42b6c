// Interval estimates and tests for the results report.
//
// A success rate over n episodes is reported with its 95 % Wilson score interval, which (unlike
// the normal approximation p ± 1.96·sqrt(p(1-p)/n)) stays inside [0, 1] and keeps its coverage
// at 0 or n successes and at the 10-30 episodes a closed-loop table has.
//
// Two planners run on the same episode seeds are compared pairwise (`ropras3 report --against`):
// the same start and the same slips make episode k of one planner the matched pair of episode
// k of the other, and a paired comparison removes the episode-to-episode spread that an
// unpaired one would have to carry. Success: the exact (conditional) McNemar test and Newcombe's
// square-and-add interval for the difference of paired proportions. Total reward: the paired
// t interval on the per-episode differences.
#pragma once

#include <vector>

namespace ropras3::sim::experiment {

struct Interval {
  double lo = 0, hi = 0;
};

// The 95 % normal quantile.
inline constexpr double kZ95 = 1.959963984540054;

// The Wilson score interval for `successes` of `n` trials at normal quantile z (1.96: 95 %).
// n = 0 gives [0, 1].
Interval wilson_interval(int successes, int n, double z = kZ95);

// A paired 2×2 table of n matched episodes: both succeed, only the first, only the second,
// neither.
struct PairedOutcomes {
  int both = 0, first_only = 0, second_only = 0, neither = 0;
  int n() const { return both + first_only + second_only + neither; }
  // Success rate of the first minus that of the second: (first_only - second_only) / n.
  double difference() const;
};

// The exact two-sided McNemar test: under "both planners succeed equally often" each discordant
// pair is a fair coin, so the p-value is the two-sided binomial tail of first_only among the
// discordant pairs at p = 1/2 (at most 1). No discordant pair gives 1.
double mcnemar_exact_p(int first_only, int second_only);

// Newcombe's (1998) method 10 for the difference of paired proportions (first - second): the
// Wilson intervals of the two margins squared and added, with the correction for the
// correlation between them (phi, with Newcombe's n/2 continuity correction when positive).
// Stays inside [-1, 1]; n = 0 gives [-1, 1].
Interval paired_difference_interval(const PairedOutcomes& t, double z = kZ95);

// The paired t interval for the mean of per-pair differences at confidence `level`, with the
// mean, its standard error and the two-sided p-value of "mean = 0". Fewer than two pairs: the
// interval is unbounded (±inf) and p is 1; all differences equal: a zero-width interval.
struct MeanDifference {
  double mean = 0, std_err = 0, p = 1;
  Interval ci;
  int n = 0;
};
MeanDifference paired_t_interval(const std::vector<double>& differences, double level = 0.95);

}  // namespace ropras3::sim::experiment
