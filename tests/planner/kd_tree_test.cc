// KdTree: nearest neighbours equal brute force in 2, 3 and 12 dimensions, including
// duplicate and collinear points (as RRT-Connect's connect steps make).
#include "planner/motion/kd_tree.h"

#include <gtest/gtest.h>

#include <vector>

#include "planner/random.h"

namespace ropras3::planner::motion {
namespace {

template <int D>
void check_against_brute_force(std::uint64_t seed) {
  Rng rng(seed);
  constexpr int kPoints = 3000;
  std::vector<double> pts(kPoints * D);
  KdTree<D> kd;
  kd.reserve(kPoints);
  for (int i = 0; i < kPoints; ++i) {
    for (int k = 0; k < D; ++k) {
      if (i % 5 == 4) {
        pts[i * D + k] = pts[(i - 1) * D + k] + (k == 0 ? 0.01 : 0.0);  // collinear runs
      } else if (i % 7 == 6) {
        pts[i * D + k] = pts[(i - 1) * D + k];  // duplicates
      } else {
        pts[i * D + k] = rng.uniform(0, 10);
      }
    }
    kd.insert(pts.data());
    if (i % 10 != 0) continue;
    for (int q = 0; q < 20; ++q) {
      double query[D];
      for (int k = 0; k < D; ++k) query[k] = rng.uniform(-1, 11);
      double best = 1e300;
      for (int j = 0; j <= i; ++j) {
        double d2 = 0;
        for (int k = 0; k < D; ++k) d2 += (query[k] - pts[j * D + k]) * (query[k] - pts[j * D + k]);
        best = std::min(best, d2);
      }
      const int got = kd.nearest(pts.data(), query);
      double d2 = 0;
      for (int k = 0; k < D; ++k)
        d2 += (query[k] - pts[got * D + k]) * (query[k] - pts[got * D + k]);
      ASSERT_EQ(d2, best) << "D " << D << " after " << i << " points";
    }
  }
}

TEST(KdTree, MatchesBruteForce2) {
  check_against_brute_force<2>(1);
}
TEST(KdTree, MatchesBruteForce3) {
  check_against_brute_force<3>(2);
}
TEST(KdTree, MatchesBruteForce12) {
  check_against_brute_force<12>(3);
}

}  // namespace
}  // namespace ropras3::planner::motion
