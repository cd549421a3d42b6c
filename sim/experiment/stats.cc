#include "sim/experiment/stats.h"

#include <algorithm>
#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>

namespace ropras3::sim::experiment {

Interval wilson_interval(int successes, int n, double z) {
  if (n <= 0) return {0, 1};
  const double p = double(successes) / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double PairedOutcomes::difference() const {
  return n() > 0 ? double(first_only - second_only) / n() : 0.0;
}

double mcnemar_exact_p(int first_only, int second_only) {
  const int discordant = first_only + second_only;
  if (discordant <= 0) return 1.0;
  // Boost.Math's binomial CDF (Debian's libboost-dev): P(X <= min(b, c)) for X ~ B(b + c, 1/2),
  // doubled for the two sides.
  const boost::math::binomial_distribution<double> coin(discordant, 0.5);
  const double tail = boost::math::cdf(coin, std::min(first_only, second_only));
  return std::min(1.0, 2 * tail);
}

Interval paired_difference_interval(const PairedOutcomes& t, double z) {
  const int n = t.n();
  if (n <= 0) return {-1, 1};
  const int first = t.both + t.first_only, second = t.both + t.second_only;
  const double p1 = double(first) / n, p2 = double(second) / n;
  const Interval w1 = wilson_interval(first, n, z), w2 = wilson_interval(second, n, z);
  // phi: the correlation of the two margins, 0 when a margin is empty; a positive A is reduced
  // by n/2 (and floored at 0), as Newcombe's method 10 does.
  double phi = 0;
  const double margins = double(first) * (n - first) * double(second) * (n - second);
  if (margins > 0) {
    const double a = double(t.both) * t.neither - double(t.first_only) * t.second_only;
    const double corrected = a > n / 2.0 ? a - n / 2.0 : (a >= 0 ? 0.0 : a);
    phi = corrected / std::sqrt(margins);
  }
  const double d = p1 - p2;
  const double dl1 = p1 - w1.lo, du1 = w1.hi - p1, dl2 = p2 - w2.lo, du2 = w2.hi - p2;
  const double lower = d - std::sqrt(std::max(0.0, dl1 * dl1 + du2 * du2 - 2 * phi * dl1 * du2));
  const double upper = d + std::sqrt(std::max(0.0, dl2 * dl2 + du1 * du1 - 2 * phi * dl2 * du1));
  return {std::max(-1.0, lower), std::min(1.0, upper)};
}

MeanDifference paired_t_interval(const std::vector<double>& differences, double level) {
  MeanDifference r;
  r.n = int(differences.size());
  if (r.n == 0) {
    r.ci = {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    return r;
  }
  double sum = 0;
  for (double d : differences) sum += d;
  r.mean = sum / r.n;
  if (r.n < 2) {
    r.ci = {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    return r;
  }
  double ss = 0;
  for (double d : differences) ss += (d - r.mean) * (d - r.mean);
  r.std_err = std::sqrt(ss / (r.n - 1) / r.n);
  if (r.std_err == 0) {
    r.ci = {r.mean, r.mean};
    r.p = r.mean == 0 ? 1.0 : 0.0;
    return r;
  }
  const boost::math::students_t_distribution<double> t(r.n - 1);
  const double q = boost::math::quantile(t, 0.5 + level / 2);
  r.ci = {r.mean - q * r.std_err, r.mean + q * r.std_err};
  r.p =
      std::min(1.0, 2 * boost::math::cdf(boost::math::complement(t, std::abs(r.mean) / r.std_err)));
  return r;
}

}  // namespace ropras3::sim::experiment
