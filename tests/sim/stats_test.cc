// The Wilson interval against published values: Newcombe (1998), "Two-sided confidence
// intervals for the single proportion", Statistics in Medicine 17, Table II, method 3 (score
// interval without continuity correction), given there to four decimals.
#include "sim/experiment/stats.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace ropras3::sim::experiment
