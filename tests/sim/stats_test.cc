// The report's statistics against published values, each test naming its source:
// - Wilson interval: Newcombe (1998), "Two-sided confidence intervals for the single
//   proportion", Statistics in Medicine 17, Table II, method 3 (score interval without
//   continuity correction), given there to four decimals.
// - Exact McNemar test and Newcombe's paired interval: the two matched-pairs examples of
//   Fagerland, Lydersen & Laake, "Statistical Analysis of Contingency Tables" (CRC 2017),
//   chapter 8 (also Fagerland, Lydersen & Laake 2013, "The McNemar test for binary matched-pairs
//   data", BMC Medical Research Methodology 13:91): Bentur et al. (2009), airway
//   hyper-responsiveness before/after stem cell transplantation, table [[1, 1], [7, 12]], and
//   Cavo et al. (2012), complete response before/after consolidation, [[59, 6], [16, 80]].
// - Paired t interval: Student's (1908) sleep data (Cushny & Peebles), extra hours of sleep
//   with two drugs on ten patients, as in R's `t.test(extra ~ group, data = sleep, paired =
//   TRUE)`: mean difference 1.58, 95 % CI [0.7001142, 2.4598858], t = 4.0621 on 9 df,
//   p = 0.002833.
#include "sim/experiment/stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace ropras3::sim::experiment {
namespace {

TEST(Stats, WilsonIntervalMatchesNewcombesTable) {
  struct Case {
    int x, n;
    double lo, hi;
  };
  for (const Case& c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605},
                        Case{0, 20, 0.0, 0.1611}, Case{1, 29, 0.0061, 0.1718}}) {
    SCOPED_TRACE(::testing::Message() << c.x << "/" << c.n);
    const Interval ci = wilson_interval(c.x, c.n);
    EXPECT_NEAR(ci.lo, c.lo, 5e-5);
    EXPECT_NEAR(ci.hi, c.hi, 5e-5);
  }
}

TEST(Stats, WilsonIntervalIsSymmetricAndInsideTheUnitInterval) {
  for (int n : {1, 10, 30}) {
    for (int x = 0; x <= n; ++x) {
      const Interval a = wilson_interval(x, n), b = wilson_interval(n - x, n);
      EXPECT_NEAR(a.lo, 1 - b.hi, 1e-12);
      EXPECT_GE(a.lo, 0);
      EXPECT_LE(a.hi, 1);
      EXPECT_LT(a.lo, double(x) / n + 1e-12);
      EXPECT_GT(a.hi, double(x) / n - 1e-12);
    }
  }
  const Interval none = wilson_interval(0, 0);
  EXPECT_EQ(none.lo, 0);
  EXPECT_EQ(none.hi, 1);
}

TEST(Stats, ExactMcNemarMatchesFagerlandsExamples) {
  // Bentur: 1 and 7 discordant pairs: 2 * (1 + 8) / 2^8 = 0.0703 (the book: 0.070).
  EXPECT_NEAR(mcnemar_exact_p(1, 7), 18.0 / 256.0, 1e-12);
  EXPECT_NEAR(mcnemar_exact_p(7, 1), 18.0 / 256.0, 1e-12);
  // Cavo: 6 and 16 discordant pairs (the book: 0.052).
  EXPECT_NEAR(mcnemar_exact_p(6, 16), 0.0525, 5e-5);
  // No discordant pair, or a balanced split: no evidence of a difference.
  EXPECT_EQ(mcnemar_exact_p(0, 0), 1.0);
  EXPECT_EQ(mcnemar_exact_p(5, 5), 1.0);
  // 0 of 10 discordant pairs one way: 2 / 2^10.
  EXPECT_NEAR(mcnemar_exact_p(10, 0), 2.0 / 1024.0, 1e-12);
}

TEST(Stats, PairedIntervalMatchesFagerlandsCavoExample) {
  // Cavo et al. (2012): estimate -0.0621, Newcombe square-and-add 95 % CI [-0.1186, -0.0046].
  const PairedOutcomes cavo{59, 6, 16, 80};
  EXPECT_NEAR(cavo.difference(), -0.0621, 5e-5);
  const Interval ci = paired_difference_interval(cavo);
  EXPECT_NEAR(ci.lo, -0.1186, 5e-5);
  EXPECT_NEAR(ci.hi, -0.0046, 5e-5);
}

TEST(Stats, PairedIntervalIsAntisymmetricAndBounded) {
  for (const PairedOutcomes& t :
       {PairedOutcomes{1, 1, 7, 12}, PairedOutcomes{30, 0, 0, 0}, PairedOutcomes{0, 30, 0, 0},
        PairedOutcomes{10, 5, 5, 10}, PairedOutcomes{0, 0, 0, 0}}) {
    SCOPED_TRACE(::testing::Message()
                 << t.both << "," << t.first_only << "," << t.second_only << "," << t.neither);
    const Interval a = paired_difference_interval(t);
    const Interval b =
        paired_difference_interval(PairedOutcomes{t.both, t.second_only, t.first_only, t.neither});
    EXPECT_NEAR(a.lo, -b.hi, 1e-12);
    EXPECT_GE(a.lo, -1);
    EXPECT_LE(a.hi, 1);
    if (t.n() > 0) {
      EXPECT_LE(a.lo, t.difference() + 1e-12);
      EXPECT_GE(a.hi, t.difference() - 1e-12);
    }
  }
  // Every pair a success for the first only: the difference is 1 and the interval excludes 0.
  EXPECT_GT(paired_difference_interval(PairedOutcomes{0, 30, 0, 0}).lo, 0.8);
}

TEST(Stats, PairedTIntervalMatchesStudentsSleepData) {
  const std::vector<double> d = {1.2, 2.4, 1.3, 1.3, 0.0, 1.0, 1.8, 0.8, 4.6, 1.4};
  const MeanDifference m = paired_t_interval(d);
  EXPECT_EQ(m.n, 10);
  EXPECT_NEAR(m.mean, 1.58, 1e-12);
  EXPECT_NEAR(m.ci.lo, 0.7001142, 5e-7);
  EXPECT_NEAR(m.ci.hi, 2.4598858, 5e-7);
  EXPECT_NEAR(m.mean / m.std_err, 4.0621, 5e-5);
  EXPECT_NEAR(m.p, 0.002833, 5e-7);
  // Too few pairs for an interval, and a constant difference.
  EXPECT_TRUE(std::isinf(paired_t_interval({3.0}).ci.hi));
  const MeanDifference same = paired_t_interval({2.0, 2.0, 2.0});
  EXPECT_EQ(same.ci.lo, 2.0);
  EXPECT_EQ(same.ci.hi, 2.0);
}

}  // namespace
}  // namespace ropras3::sim::experiment
