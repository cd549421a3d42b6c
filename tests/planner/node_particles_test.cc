#include "planner/solvers/node_particles.h"

#include <gtest/gtest.h>

#include <vector>

namespace ropras3::planner::solvers {
namespace {

pomdp::State numbered(int i) {
  pomdp::State s;
  s.x[0] = double(i);
  return s;
}

// Below the bound a node keeps every state, in order, and draws nothing from the generator
// (so the plans of small trees are what they were before the bound).
TEST(NodeParticles, BelowTheBoundEveryStateIsKeptAndNothingIsDrawn) {
  std::vector<pomdp::State> kept;
  std::uint64_t reached = 0;
  Rng rng(5), untouched(5);
  for (int i = 0; i < int(kNodeParticles); ++i) keep_particle(kept, reached, numbered(i), rng);
  ASSERT_EQ(kept.size(), kNodeParticles);
  EXPECT_EQ(reached, kNodeParticles);
  for (std::size_t i = 0; i < kept.size(); ++i) ASSERT_EQ(kept[i].x[0], double(i));
  EXPECT_EQ(rng(), untouched());
}

// Past the bound the kept states are a uniform sample of all that reached the node: with
// 10 x the bound, each tenth of the arrivals holds about a tenth of the kept states (binomial
// sd about 19 of 410), early ones as often as late ones.
TEST(NodeParticles, PastTheBoundTheKeptStatesAreAUniformSampleOfAllThatReachedTheNode) {
  std::vector<pomdp::State> kept;
  std::uint64_t reached = 0;
  Rng rng(11);
  const int n = 10 * int(kNodeParticles);
  for (int i = 0; i < n; ++i) keep_particle(kept, reached, numbered(i), rng);
  ASSERT_EQ(kept.size(), kNodeParticles);
  EXPECT_EQ(reached, std::uint64_t(n));
  std::vector<int> per_tenth(10, 0);
  for (const pomdp::State& s : kept) per_tenth[std::size_t(s.x[0]) * 10 / std::size_t(n)] += 1;
  for (int t = 0; t < 10; ++t) {
    EXPECT_GT(per_tenth[t], int(kNodeParticles) / 10 - 120) << "tenth " << t;
    EXPECT_LT(per_tenth[t], int(kNodeParticles) / 10 + 120) << "tenth " << t;
  }
}

}  // namespace
}  // namespace ropras3::planner::solvers
