#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>

#include "planner/pomdp/belief.h"
#include "planner/scenarios/dronetag_model.h"
#include "planner/scenarios/lightdark_model.h"
#include "planner/scenarios/navigation_model.h"
#include "tests/planner/scene_builder.h"

namespace ropras3::planner::pomdp {
namespace {
using namespace planner::scenarios;

using testing::at;

// A discretised Light-Dark: the prior is a distribution over a grid of cells around the
// light's edge; after one east move and a reading, the particle posterior must match the
// exact Bayes filter p(s' | o) ∝ p(o | s') sum_s T(s' | s, E) b(s) on the same grid.
TEST(ParticleBelief, MatchesExactBayesFilterOnDiscretisedLightDark) {
  const Scene scene = testing::lightdark(5);
  const LightDarkModel m(scene);
  const double lx = m.episode().light_x;
  // Grid: x in {lx - 1, lx - 0.5, lx}, y in {3, 3.5, 4}; the east move takes x to the right.
  std::vector<std::pair<State, double>> prior;
  double total = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double w = 1 + i + 2 * j;
      prior.push_back({at(lx - 1 + 0.5 * i, 3 + 0.5 * j), w});
      total += w;
    }
  for (auto& [s, w] : prior) w /= total;
  // Particles drawn from the prior.
  Rng rng(1);
  const std::size_t n = 30000;
  std::vector<State> ps;
  for (std::size_t k = 0; k < n; ++k) {
    double u = rng.uniform();
    std::size_t c = 0;
    while (c + 1 < prior.size() && (u -= prior[c].second) > 0) ++c;
    ps.push_back(prior[c].first);
  }
  ParticleBelief b(std::move(ps));
  b.resample_ess = 0;  // compare weights, not a resampled set
  b.collapse_ess = 0;  // the grid is the prior itself: no re-seeding off it
  // The robot was at (lx - 0.5, 3.5) and moved east into the light: a reading near (lx, 3.5).
  Observation o;
  o.reading = true;
  o.n = 2;
  o.v[0] = lx + 0.05;
  o.v[1] = 3.45;
  const Move east = 0;
  b.update(m, std::span<const Move>(&east, 1), o, rng);

  // Exact filter.
  std::map<std::pair<long, long>, double> exact, approx;
  auto cell = [](const State& s) {
    return std::make_pair(std::lround(s.x[0] * 2), std::lround(s.x[1] * 2));
  };
  double z = 0;
  for (const auto& [s, w] : prior) {
    const Step st = m.step(s, std::span<const Move>(&east, 1), rng);
    const double p = w * std::exp(m.log_likelihood(o, st.next));
    exact[cell(st.next)] += p;
    z += p;
  }
  for (auto& [k, p] : exact) p /= z;
  for (std::size_t i = 0; i < b.size(); ++i) approx[cell(b.particle(i))] += b.weight(i);
  for (const auto& [k, p] : exact) EXPECT_NEAR(approx[k], p, 0.01) << k.first << "," << k.second;
}

TEST(ParticleBelief, NullObservationRulesOutTheLitCells) {
  const Scene scene = testing::lightdark(5);
  const LightDarkModel m(scene);
  const double lx = m.episode().light_x;
  ParticleBelief b({at(lx - 0.5, 3), at(lx - 1.5, 3)});
  b.resample_ess = 0;
  Rng rng(2);
  const Move east = 0;
  b.update(m, std::span<const Move>(&east, 1), Observation{}, rng);
  // The first particle moved into the light and would have had a reading.
  EXPECT_LT(b.weight(0), 1e-12);
  EXPECT_NEAR(b.weight(1), 1.0, 1e-12);
}

// Light-Dark's moves are noise-free: a reading explained by one state of the belief, 2.5
// reading deviations from it, must re-seed the belief around the reading rather than leave
// a thousand copies of that one point, which no later move would spread (a 0.1 s episode,
// seed 2026 episode 11, then believed itself at the goal 0.7 m from the truth and timed out).
// The state is held by 100 copies (as resampling leaves them), so the plain effective sample
// size, 100, does not show the collapse; the count of distinct states does.
TEST(ParticleBelief, ReseedsAroundAReadingThatOneParticleExplainsWhenMotionIsNoiseFree) {
  const Scene scene = testing::lightdark(5);
  const LightDarkModel m(scene);
  ASSERT_TRUE(m.noise_free_motion());
  const double lx = m.episode().light_x;
  // One state (100 copies) steps east into the light at (lx, 3); the rest stay in the dark.
  std::vector<State> ps(900, at(lx - 1.5, 3));
  ps.insert(ps.end(), 100, at(lx - 0.5, 3));
  ParticleBelief b(std::move(ps));
  EXPECT_NEAR(b.distinct_effective_size(m), 1 / (0.9 * 0.9 + 0.1 * 0.1), 1e-9);
  Observation o;
  o.reading = true;
  o.n = 2;
  o.v[0] = lx + 0.03;
  o.v[1] = 3.25;
  ASSERT_GT(m.log_likelihood(o, at(lx, 3)), Model::kImpossibleLogLikelihood + 1)
      << "the one lit particle explains the reading";
  Rng rng(5);
  const Move east = 0;
  const UpdateReport r = b.update(m, std::span<const Move>(&east, 1), o, rng);
  EXPECT_TRUE(r.reinvigorated);
  int near = 0, at_old = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const double dx = b.particle(i).x[0] - o.v[0], dy = b.particle(i).x[1] - o.v[1];
    near += std::hypot(dx, dy) < 0.3 && std::abs(b.particle(i).x[1] - 3) > 1e-9;
    at_old += std::abs(b.particle(i).x[0] - lx) < 1e-12 && std::abs(b.particle(i).x[1] - 3) < 1e-12;
  }
  EXPECT_GT(near, 300) << "particles drawn about the reading";
  EXPECT_GT(at_old, 300) << "the explaining particle is kept too";
  // The same set with collapse_ess 0 keeps only copies of the one state (as before).
  std::vector<State> ps2(900, at(lx - 1.5, 3));
  ps2.insert(ps2.end(), 100, at(lx - 0.5, 3));
  ParticleBelief off(std::move(ps2));
  off.collapse_ess = 0;
  EXPECT_FALSE(off.update(m, std::span<const Move>(&east, 1), o, rng).reinvigorated);
  off.resample(rng);
  for (std::size_t i = 0; i < off.size(); ++i) EXPECT_NEAR(off.particle(i).x[1], 3, 1e-12);
}

TEST(ParticleBelief, ReinvigoratesWhenNoParticleExplainsTheReading) {
  const Scene scene = testing::small_maze();
  const NavigationModel m(scene, testing::box_free_space(scene));
  Rng rng(3);
  ParticleBelief b = ParticleBelief::initial(m, 500, rng);
  Observation o;  // a landmark reading far from both spawns
  o.reading = true;
  o.n = 2;
  o.v[0] = 8;
  o.v[1] = 15;
  const Move north = 2;
  const UpdateReport r = b.update(m, std::span<const Move>(&north, 1), o, rng);
  EXPECT_TRUE(r.reinvigorated);
  const BeliefSummary s = b.summary(m);
  EXPECT_TRUE(std::isfinite(s.mean.x()));
  int near = 0;
  for (std::size_t i = 0; i < b.size(); ++i)
    near += std::hypot(b.particle(i).x[0] - 8, b.particle(i).x[1] - 15) < 1;
  EXPECT_GT(near, 100);
}

// Drone Tag: every particle predicted a capture the truth did not make (the drone passed the
// believed target, which was a metre off). The next reading says the run goes on: the belief
// must re-seed around it, not keep the ended particles that no reading can ever explain
// (seen in a 1 s Drone Tag episode: 330 steps planned from a belief that thought it had won).
TEST(ParticleBelief, ReseedsWhenEveryParticleEndedButTheRunGoesOn) {
  const Scene scene = testing::drone_arena();
  const DroneTagModel m(scene, testing::box_free_space(scene, 0.1));
  Rng rng(11);
  State s = m.sample_initial(rng);
  const Eigen::Vector3d d0 = m.robot_position(s, 0);
  for (int a = 0; a < 3; ++a) s.x[12 + a] = d0[a] + (a == 0 ? 0.5 : 0.0);
  s.terminal = true;  // the model's capture
  ParticleBelief b(std::vector<State>(200, s));
  Observation o;  // the truth: not captured, the target read 2 m north of drone 0
  o.reading = true;
  o.n = 15;
  for (int i = 0; i < 12; ++i) o.v[i] = s.x[i];
  const Eigen::Vector3d read = d0 + Eigen::Vector3d(0, 2, 0);
  for (int a = 0; a < 3; ++a) o.v[12 + a] = read[a];
  const std::array<Move, 4> joint{0, 0, 0, 0};
  // The drones stay put: the joint move is undone by conditioning on the observed positions.
  const UpdateReport r = b.update(m, joint, o, rng);
  EXPECT_TRUE(r.reinvigorated);
  int live_near = 0;
  for (std::size_t i = 0; i < b.size(); ++i)
    live_near += !b.particle(i).terminal && (m.target_position(b.particle(i)) - read).norm() < 1.5;
  EXPECT_GT(live_near, 50);
}

TEST(ParticleBelief, EntropyAndSummary) {
  const Scene scene = testing::small_maze();
  const NavigationModel m(scene, testing::box_free_space(scene));
  std::vector<State> one(100, at(3, 3));
  EXPECT_DOUBLE_EQ(ParticleBelief(one).normalized_entropy(m), 0.0);
  std::vector<State> spread;
  for (int i = 0; i < 100; ++i) spread.push_back(at(i % 10 + 0.5, i / 10 + 0.5));
  EXPECT_NEAR(ParticleBelief(spread).normalized_entropy(m), 1.0, 1e-12);
  std::vector<State> two(50, at(3, 3));
  two.insert(two.end(), 50, at(3, 12));
  const ParticleBelief b(two);
  const BeliefSummary s = b.summary(m);
  EXPECT_NEAR(s.mean.y(), 7.5, 1e-12);
  EXPECT_NEAR(s.spread.y(), 4.5, 1e-9);
  EXPECT_NEAR(s.entropy, std::log(2.0) / std::log(100.0), 1e-12);
  // Systematic resampling keeps a balanced belief balanced.
  ParticleBelief c(two);
  Rng rng(4);
  c.resample(rng);
  EXPECT_NEAR(c.summary(m).mean.y(), 7.5, 0.1);
}

// The executor's risk check (replan_risk): the share of the belief whose next move ends in a
// danger zone, slips included, and never the horizon's end, which is no penalty.
TEST(LossProbability, IsTheBeliefsShareOfMovesIntoDanger) {
  Scene scene = testing::small_maze();  // danger over x in [11.4, 14.6], y in [5.4, 10.6]
  const Move east = 0;
  const std::span<const Move> joint(&east, 1);
  for (const double slip : {0.0, 0.2}) {
    scene.params.slip_prob = slip;
    const NavigationModel m(scene, testing::box_free_space(scene));
    std::vector<State> ps(1000, at(11, 8));  // one step west of the zone
    ps.insert(ps.end(), 3000, at(3, 3));     // far from it
    const ParticleBelief b(ps);
    Rng rng(3);
    // A slip turns the move north or south, along the zone's west edge and not into it.
    EXPECT_NEAR(loss_probability(m, b, joint, rng), 0.25 * (1 - slip), 0.02) << "slip " << slip;
  }
  const NavigationModel m(scene, testing::box_free_space(scene));
  Rng rng(4);
  EXPECT_EQ(loss_probability(m, ParticleBelief(std::vector<State>(50, at(3, 3))), joint, rng), 0);
  // The last step of the horizon ends the episode at the step's own cost: not a loss.
  State last = at(3, 3);
  last.t = scene.params.max_steps - 1;
  ASSERT_TRUE(m.step(last, joint, rng).next.terminal);
  EXPECT_EQ(loss_probability(m, ParticleBelief(std::vector<State>(50, last)), joint, rng), 0);
}

// Over several moves the risks add up along each particle's own path: east, then south twice
// from just north of the zone's corner enters it on the second move, not the first.
TEST(LossProbability, CountsEveryMoveOfTheSequence) {
  Scene scene = testing::small_maze();  // danger over x in [11.4, 14.6], y in [5.4, 10.6]
  scene.params.slip_prob = 0.0;
  const NavigationModel m(scene, testing::box_free_space(scene));
  const std::vector<Move> path = {Move(0), Move(3), Move(3)};  // E, S, S
  const ParticleBelief b(std::vector<State>(100, at(11, 11)));
  Rng rng(5);
  EXPECT_EQ(loss_probability(m, b, std::span<const Move>(path).first(1), rng), 0);
  EXPECT_DOUBLE_EQ(loss_probability(m, b, path, rng), 1.0);
  // A particle counts once, though it would stay in the zone for the third move.
  std::vector<State> ps(100, at(11, 11));
  ps.insert(ps.end(), 100, at(3, 3));
  EXPECT_DOUBLE_EQ(loss_probability(m, ParticleBelief(ps), path, rng), 0.5);
}

}  // namespace
}  // namespace ropras3::planner::pomdp
