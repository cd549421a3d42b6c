// NearestNeighbors: the nearest node equals brute force (up to float rounding of the keys) in 2,
// 3 and 12 dimensions, for random points, duplicates, collinear runs and RRT-like outward growth,
// through the linear-scan phase, the switch to the k-d tree and its leaf splits.
#include "planner/motion/nearest.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "planner/random.h"

namespace ropras3::planner::motion {
namespace {

enum class Layout { Uniform, Outward };

template <int D>
void check_against_brute_force(std::uint64_t seed, int points, Layout layout) {
  Rng rng(seed);
  std::vector<double> pts(std::size_t(points) * D);
  NearestNeighbors<D> nn;
  nn.reserve(points);
  int checked = 0;
  for (int i = 0; i < points; ++i) {
    double* p = &pts[std::size_t(i) * D];
    if (i > 0 && i % 5 == 4) {
      for (int k = 0; k < D; ++k) p[k] = p[k - D] + (k == 0 ? 0.01 : 0.0);  // collinear runs
    } else if (i > 0 && i % 7 == 6) {
      for (int k = 0; k < D; ++k) p[k] = p[k - D];  // duplicates
    } else if (layout == Layout::Outward && i > 0) {
      // A step of at most 1 from a random earlier node, as RRT extensions grow a tree.
      const double* from = &pts[std::size_t(rng.below(std::uint64_t(i))) * D];
      for (int k = 0; k < D; ++k) p[k] = from[k] + rng.uniform(-1, 1) / std::sqrt(double(D));
    } else {
      for (int k = 0; k < D; ++k) p[k] = rng.uniform(0, 10);
    }
    nn.insert(pts.data());
    ASSERT_EQ(nn.size(), i + 1);
    if (i % 13 != 0 && i + 1 != points) continue;
    for (int q = 0; q < 8; ++q) {
      double query[D];
      for (int k = 0; k < D; ++k) query[k] = rng.uniform(-1, 11);
      if (q == 0)  // a query exactly at a node
        for (int k = 0; k < D; ++k) query[k] = pts[std::size_t(rng.below(i + 1)) * D + k];
      double best = 1e300;
      for (int j = 0; j <= i; ++j) {
        double d2 = 0;
        for (int k = 0; k < D; ++k) d2 += std::pow(query[k] - pts[std::size_t(j) * D + k], 2);
        best = std::min(best, d2);
      }
      const int got = nn.nearest(pts.data(), query);
      ASSERT_GE(got, 0);
      ASSERT_LE(got, i);
      double d2 = 0;
      for (int k = 0; k < D; ++k) d2 += std::pow(query[k] - pts[std::size_t(got) * D + k], 2);
      // Keys are floats: distances agree to about 1e-6 m at these coordinates.
      ASSERT_LE(std::sqrt(d2), std::sqrt(best) + 2e-5) << "D " << D << " after " << i + 1;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
  if (NearestNeighbors<D>::kTreeFrom > 0 && points > NearestNeighbors<D>::kTreeFrom)
    EXPECT_TRUE(nn.uses_tree());
  else
    EXPECT_FALSE(nn.uses_tree());
}

TEST(NearestNeighbors, MatchesBruteForce2) {
  check_against_brute_force<2>(1, 6000, Layout::Uniform);
  check_against_brute_force<2>(11, 6000, Layout::Outward);
}
TEST(NearestNeighbors, MatchesBruteForce3) {
  check_against_brute_force<3>(2, 5000, Layout::Uniform);
  check_against_brute_force<3>(12, 5000, Layout::Outward);
}
TEST(NearestNeighbors, MatchesBruteForce12) {
  check_against_brute_force<12>(3, 3000, Layout::Uniform);
  check_against_brute_force<12>(13, 3000, Layout::Outward);
}

// The linear scan answers exactly what one running minimum over the blocks in order answers:
// the least float distance (computed as the scan computes it), and among nodes at that
// distance the one in the lowest lane, then the earliest block. The scan's four chains of
// minima must merge to that same node; duplicates make ties frequent.
template <int D>
void check_ties_against_one_chain(std::uint64_t seed) {
  using NN = NearestNeighbors<D>;
  constexpr int kW = NN::kW;
  const int points = std::min(NN::kTreeFrom > 0 ? NN::kTreeFrom : 1 << 30, 40 * kW + 5);
  Rng rng(seed);
  std::vector<double> pts(std::size_t(points) * D);
  NN nn;
  nn.reserve(points);
  for (int i = 0; i < points; ++i) {
    double* p = &pts[std::size_t(i) * D];
    if (i >= 3 && rng.below(2) == 0) {  // a copy of an earlier node: ties
      const double* from = &pts[std::size_t(rng.below(std::uint64_t(i))) * D];
      for (int k = 0; k < D; ++k) p[k] = from[k];
    } else {
      for (int k = 0; k < D; ++k) p[k] = double(rng.below(4));  // a coarse grid: more ties
    }
    nn.insert(pts.data());
    if (i % 3 != 0 && i + 1 != points) continue;
    for (int q = 0; q < 4; ++q) {
      float qf[D];
      double query[D];
      for (int k = 0; k < D; ++k) {
        query[k] = double(rng.below(4)) + (q == 0 ? 0.0 : 0.5);
        qf[k] = float(query[k]);
      }
      int want = -1;
      float want_d2 = 0;
      for (int j = 0; j <= i; ++j) {
        float d2 = 0.0f;
        for (int k = 0; k < D; ++k) {
          const float diff = float(pts[std::size_t(j) * D + k]) - qf[k];
          d2 += diff * diff;
        }
        const bool lower_lane =
            want >= 0 && (j % kW < want % kW || (j % kW == want % kW && j / kW < want / kW));
        if (want < 0 || d2 < want_d2 || (d2 == want_d2 && lower_lane)) {
          want = j;
          want_d2 = d2;
        }
      }
      ASSERT_EQ(nn.nearest(pts.data(), query), want) << "D " << D << " after " << i + 1;
    }
  }
  EXPECT_FALSE(nn.uses_tree());
}

TEST(NearestNeighbors, ScanBreaksTiesAsOneChainDoes) {
  check_ties_against_one_chain<2>(21);
  check_ties_against_one_chain<3>(22);
  check_ties_against_one_chain<12>(23);
}

TEST(NearestNeighbors, ClearStartsOverAndSmallCapacities) {
  std::vector<double> pts = {0, 0, 5, 5, 1, 1};
  NearestNeighbors<2> nn;
  nn.reserve(3);
  for (int i = 0; i < 3; ++i) nn.insert(pts.data());
  const double q[2] = {4, 4.5};
  EXPECT_EQ(nn.nearest(pts.data(), q), 1);
  nn.clear();
  EXPECT_EQ(nn.size(), 0);
  nn.insert(pts.data());  // node 0 again
  EXPECT_EQ(nn.nearest(pts.data(), q), 0);
  nn.insert(pts.data());  // past capacity is ignored
  nn.insert(pts.data());
  nn.insert(pts.data());
  EXPECT_EQ(nn.size(), 3);
}

}  // namespace
}  // namespace ropras3::planner::motion
