// The sampling heuristics propose targets with the distributions heuristics/targets.h
// documents, and the entropy heuristic's H is the spread measure pomdp::Uncertainty. Each test
// draws many targets with a fixed seed and compares the shares with the documented ones; a
// tolerance is about four standard deviations of the share it bounds.
#include "planner/heuristics/targets.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "planner/agent/kit.h"
#include "planner/pomdp/belief.h"
#include "planner/pomdp/rules.h"
#include "planner/scenarios/dronetag_model.h"
#include "planner/scenarios/navigation_model.h"
#include "planner/scenarios/scenario.h"
#include "planner/solvers/lattice_planner.h"
#include "tests/planner/scene_builder.h"

namespace ropras3::planner::heuristics {
namespace {
using testing::make_box;
using testing::make_region;

using testing::at;

// The share of n draws of t's targets at s that `counts` accepts (it may check each draw too).
template <class Counts>
double share_of(const TargetSampler& t, const pomdp::State& s, Rng& rng, int n, Counts counts) {
  std::vector<Eigen::Vector3d> out;
  int hits = 0;
  for (int i = 0; i < n; ++i) {
    t.sample(s, 0.0, rng, out);
    hits += counts(out) ? 1 : 0;
  }
  return double(hits) / n;
}

// 40 x 20, unit steps, a wall block at x 18..22, y 0..8; a goal and three landmarks, 2 x 2
// each, at distances 3, sqrt(34) and sqrt(386) from the robot at (10, 10).
struct Field {
  Scene scene;
  pomdp::FreeSpace free;
  std::unique_ptr<scenarios::NavigationModel> model;
  Field() {
    scene.bounds.lo = {0, 0, 0};
    scene.bounds.hi = {40, 20, 1};
    scene.robot.dims = 2;
    scene.robot.fixed_z = 0.5;
    scene.params.step_size = 1;
    scene.boxes.push_back(make_box({20, 4, 0.5}, {2, 4, 0.5}));
    scene.regions.push_back(make_region(RegionKind::Goal, {36, 16, 0.5}, {1, 1, 0.5}));
    scene.regions.push_back(make_region(RegionKind::Landmark, {6, 10, 0.5}, {1, 1, 0.5}));
    scene.regions.push_back(make_region(RegionKind::Landmark, {14, 16, 0.5}, {1, 1, 0.5}));
    scene.regions.push_back(make_region(RegionKind::Landmark, {30, 4, 0.5}, {1, 1, 0.5}));
    scene.regions.push_back(make_region(RegionKind::Spawn, {2, 2, 0.5}, {0.5, 0.5, 0.5}));
    free = testing::box_free_space(scene, 0.2);
    model = std::make_unique<scenarios::NavigationModel>(scene, free);
  }
  TargetSampler sampler(const std::string& kind, TargetOptions o = {}) const {
    return TargetSampler(*model, free, kind, o);
  }
  // 0: the goal, 1-3: the landmarks in order, 4: none of them.
  int region_of(const Eigen::Vector3d& p) const {
    for (int i = 0; i < 4; ++i)
      if (scene.regions[std::size_t(i)].contains(p)) return i;
    return 4;
  }
  // The documented share of each landmark for `distance`: 1 / (d + step), normalised.
  std::array<double, 3> by_distance(const Eigen::Vector3d& p) const {
    std::array<double, 3> w{};
    double total = 0;
    for (int i = 0; i < 3; ++i)
      total += w[i] = 1 / (pomdp::rules::distance_to(scene.regions[std::size_t(i + 1)], p, true) +
                           scene.params.step_size);
    for (double& x : w) x /= total;
    return w;
  }
};

const Eigen::Vector3d kRobot(10, 10, 0.5);

// Shares of each region among n single-robot targets from the robot at kRobot; every target
// must be free.
std::array<double, 5> shares(const Field& f, const TargetSampler& t, double entropy, int n,
                             std::uint64_t seed, std::vector<Eigen::Vector3d>* none = nullptr) {
  Rng rng(seed);
  std::array<double, 5> count{};
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < n; ++i) {
    t.sample(at(kRobot.x(), kRobot.y()), entropy, rng, out);
    EXPECT_EQ(out.size(), 1u);
    EXPECT_TRUE(f.free.valid(out[0])) << out[0].transpose();
    EXPECT_EQ(out[0].z(), 0.5);
    const int r = f.region_of(out[0]);
    count[r] += 1.0 / n;
    if (none && r == 4) none->push_back(out[0]);
  }
  return count;
}

TEST(Targets, TheLandmarkDistancesAreTheOnesTheExpectationsAssume) {
  const Field f;
  EXPECT_DOUBLE_EQ(pomdp::rules::distance_to(f.scene.regions[1], kRobot, true), 3);
  EXPECT_DOUBLE_EQ(pomdp::rules::distance_to(f.scene.regions[2], kRobot, true), std::sqrt(34.0));
  const auto w = f.by_distance(kRobot);
  EXPECT_GT(w[0], 0.5);  // shares 0.56, 0.33, 0.11: far from uniform
  EXPECT_LT(w[2], 0.15);
}

// uniform: the goal with probability goal_prob, else one of the landmarks, each equally likely.
TEST(Targets, UniformIsTheGoalWithGoalProbElseAnyLandmarkEqually) {
  const Field f;
  constexpr int kN = 20000;  // sd of a share <= sqrt(0.25 / 20000) = 0.0035
  for (const double goal_prob : {0.5, 0.2}) {
    SCOPED_TRACE(goal_prob);
    const auto s = shares(f, f.sampler("uniform", {goal_prob, 0}), 0.0, kN, 1);
    EXPECT_NEAR(s[0], goal_prob, 0.015);
    for (int i = 1; i <= 3; ++i) EXPECT_NEAR(s[i], (1 - goal_prob) / 3, 0.015) << "landmark " << i;
    EXPECT_EQ(s[4], 0);
  }
}

// distance: the goal with probability goal_prob, else a landmark with probability proportional
// to 1 / (distance + step).
TEST(Targets, DistanceWeighsLandmarksByInverseDistance) {
  const Field f;
  constexpr int kN = 20000;
  const auto w = f.by_distance(kRobot);
  const auto s = shares(f, f.sampler("distance"), 0.0, kN, 2);
  EXPECT_NEAR(s[0], 0.5, 0.015);
  for (int i = 1; i <= 3; ++i) EXPECT_NEAR(s[i], 0.5 * w[i - 1], 0.015) << "landmark " << i;
  EXPECT_EQ(s[4], 0);
}

// entropy: the goal with probability 1 - H (H clamped to [0, 1]; goal_prob plays no part), else
// a landmark as `distance` chooses one.
TEST(Targets, EntropyIsTheGoalWithProbabilityOneMinusH) {
  const Field f;
  constexpr int kN = 10000;  // sd of a share <= 0.005
  const auto w = f.by_distance(kRobot);
  const TargetSampler t = f.sampler("entropy", {0.2, 0});
  for (const double h : {0.0, 0.3, 0.75, 1.0, 1.4, -0.3}) {
    SCOPED_TRACE(h);
    const double lost = std::clamp(h, 0.0, 1.0);
    const auto s = shares(f, t, h, kN, 3);
    EXPECT_NEAR(s[0], 1 - lost, 0.02);
    for (int i = 1; i <= 3; ++i) EXPECT_NEAR(s[i], lost * w[i - 1], 0.02) << "landmark " << i;
  }
}

// Any heuristic with epsilon: with probability epsilon the target is a uniformly drawn free
// configuration. The free space has as much area left of x = 20 as right of it (outside the
// regions), so such targets fall on either side equally often, and none in the wall.
TEST(Targets, EpsilonMixesInUniformFreeConfigurations) {
  const Field f;
  constexpr int kN = 20000;
  constexpr double kEps = 0.3;
  const auto w = f.by_distance(kRobot);
  std::vector<Eigen::Vector3d> none;
  const auto s = shares(f, f.sampler("distance", {0.5, kEps}), 0.0, kN, 4, &none);
  // Free area: 800 less the wall grown by the 0.2 margin (4.4 x 8.2); each region covers 4.
  const double free_area = 800 - 4.4 * 8.2, region = 4 / free_area;
  EXPECT_NEAR(s[4], kEps * (1 - 4 * region), 0.015);
  EXPECT_NEAR(s[0], (1 - kEps) * 0.5 + kEps * region, 0.015);
  for (int i = 1; i <= 3; ++i)
    EXPECT_NEAR(s[i], (1 - kEps) * 0.5 * w[i - 1] + kEps * region, 0.015) << "landmark " << i;
  double left = 0;
  for (const auto& p : none) left += p.x() < 20 ? 1.0 / double(none.size()) : 0.0;
  EXPECT_NEAR(left, 0.5, 0.03);  // about 5900 draws: sd 0.0065
}

// ---- Drone Tag ------------------------------------------------------------------------------

struct Arena {
  Scene scene = testing::drone_arena();
  pomdp::FreeSpace free = testing::box_free_space(scene, 0.1);
  scenarios::DroneTagModel model{scene, free};
  pomdp::State state(const Eigen::Vector3d& target,
                     const std::array<Eigen::Vector3d, 4>& drones) const {
    Rng rng(0);
    pomdp::State s = model.sample_initial(rng);
    model.set_target_position(s, target);
    for (int i = 0; i < 4; ++i) model.set_robot_position(s, i, drones[i]);
    return s;
  }
};

// drone: the drone nearest the particle's target heads for it; each other drone for its own
// uniformly drawn free position in the arena.
TEST(Targets, DroneSendsTheNearestDroneToTheTargetAndTheOthersAnywhere) {
  const Arena a;
  TargetOptions paper;
  paper.intercept_prob = 0;  // the paper's heuristic
  const TargetSampler t(a.model, a.free, "drone", paper);
  const Eigen::Vector3d target(20, 20, 2);
  for (const int nearest : {1, 3}) {
    SCOPED_TRACE(nearest);
    std::array<Eigen::Vector3d, 4> drones{Eigen::Vector3d(5, 5, 2), Eigen::Vector3d(25, 5, 2),
                                          Eigen::Vector3d(5, 25, 2), Eigen::Vector3d(28, 28, 2)};
    drones[std::size_t(nearest)] = {18, 21, 2};
    const pomdp::State s = a.state(target, drones);
    Rng rng(5);
    std::vector<Eigen::Vector3d> out;
    constexpr int kN = 4000;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    double west = 0;
    for (int i = 0; i < kN; ++i) {
      t.sample(s, 0.0, rng, out);
      ASSERT_EQ(out.size(), 4u);
      for (int d = 0; d < 4; ++d) {
        if (d == nearest) {
          EXPECT_EQ(out[d], target);
          continue;
        }
        EXPECT_TRUE(a.free.valid(out[d]));
        mean += out[d] / (3.0 * kN);
        west += out[d].x() < 15 ? 1.0 / (3.0 * kN) : 0.0;
      }
      EXPECT_NE(out[(nearest + 1) % 4], out[(nearest + 2) % 4]) << "independent draws";
    }
    // Uniform in 30 x 30 x 4: sd of the mean x, y 0.08 and of z 0.011 over 12000 draws.
    EXPECT_NEAR(mean.x(), 15, 0.35);
    EXPECT_NEAR(mean.y(), 15, 0.35);
    EXPECT_NEAR(mean.z(), 2, 0.05);
    EXPECT_NEAR(west, 0.5, 0.02);
  }
}

// epsilon applies to the team: with probability epsilon every drone's target is a free
// configuration, so the nearest drone heads for the target only 1 - epsilon of the time.
TEST(Targets, EpsilonGivesTheWholeTeamFreeConfigurations) {
  const Arena a;
  const TargetSampler t(a.model, a.free, "drone", {0.5, 0.3});
  const Eigen::Vector3d target(20, 20, 2);
  const pomdp::State s = a.state(target, {Eigen::Vector3d(5, 5, 2), Eigen::Vector3d(18, 21, 2),
                                          Eigen::Vector3d(5, 25, 2), Eigen::Vector3d(28, 28, 2)});
  Rng rng(6);
  const double chased = share_of(t, s, rng, 4000, [&](const auto& out) {  // sd 0.0072
    for (const auto& p : out) EXPECT_TRUE(a.free.valid(p));
    return out[1] == target;
  });
  EXPECT_NEAR(chased, 0.7, 0.03);
}

// intercept_prob: the target at x 28 flees the chaser west of it, out through the east edge and
// back in at the west one; with probability intercept_prob the drone nearest that point (not
// the chaser) is sent a step or two in from where the target comes back in.
TEST(Targets, InterceptSendsADroneToWhereTheFleeingTargetComesBackIn) {
  const Arena a;
  TargetOptions o;
  o.intercept_prob = 0.5;  // the default
  const TargetSampler t(a.model, a.free, "drone", o);
  const Eigen::Vector3d target(28, 15, 2);
  const pomdp::State s = a.state(target, {Eigen::Vector3d(25.5, 15, 2), Eigen::Vector3d(5, 14, 2),
                                          Eigen::Vector3d(5, 25, 2), Eigen::Vector3d(25, 28, 2)});
  Eigen::Vector3d wait;
  ASSERT_TRUE(a.model.interception_point(s, wait));
  EXPECT_LT(wait.x(), 2.0);  // in from the west edge
  EXPECT_NEAR(wait.y(), 15, 1e-9);
  EXPECT_NEAR(wait.z(), 2, 1e-9);
  Rng rng(7);
  const double waited = share_of(t, s, rng, 4000, [&](const auto& out) {  // sd 0.008
    EXPECT_EQ(out[0], target);                                            // the chaser still chases
    EXPECT_NE(out[2], wait);
    return out[1] == wait;  // drone 1 is the nearest to the point
  });
  EXPECT_NEAR(waited, 0.5, 0.03);
  std::vector<Eigen::Vector3d> out;
  // Without it the drones are sent anywhere (the paper's heuristic).
  o.intercept_prob = 0;
  const TargetSampler plain(a.model, a.free, "drone", o);
  plain.sample(s, 0.0, rng, out);
  EXPECT_NE(out[1], wait);
}

// ---- The entropy heuristic's H --------------------------------------------------------------

// H is the spread measure: the weighted mean distance of the particles from their weighted
// coordinate-wise median, over the localisation radius (the small maze states two steps), capped
// at 1.
TEST(Targets, EntropyHeuristicsHIsTheSpreadOverTheLocalisationRadius) {
  Scene scene = testing::small_maze();
  auto kit_for = [](const Scene& s) {
    const pomdp::FreeSpace free = testing::box_free_space(s);
    agent::KitOptions o;
    o.heuristic = "entropy";
    return agent::PlannerKit(s, free, solvers::lattice_plan_fn(s, free), o);
  };
  const agent::PlannerKit kit = kit_for(scene);
  const pomdp::Uncertainty& u = kit.context().uncertainty;
  const pomdp::Model& m = kit.model();
  EXPECT_EQ(u.measure, pomdp::Uncertainty::Measure::Spread);
  const std::vector<pomdp::State> ps{at(3, 5), at(3, 5), at(6, 5)};
  // Median x 3: distances 0, 0, 3, mean 1, over 2 steps.
  EXPECT_DOUBLE_EQ(u(m, ps), 0.5);
  // Weighted: the median moves to the heavy particle at 6: mean distance 0.2 * 3.
  const std::vector<double> w{0.1, 0.1, 0.8};
  EXPECT_NEAR(u(m, ps, w), 0.3, 1e-12);
  // Both axes count (Euclidean): a particle 3 east and 4 north of two others: 5 / 3 / 2.
  EXPECT_NEAR(u(m, std::vector<pomdp::State>{at(3, 5), at(3, 5), at(6, 9)}), 5.0 / 6, 1e-12);
  // Capped at 1 far apart.
  EXPECT_DOUBLE_EQ(u(m, std::vector<pomdp::State>{at(3, 3), at(3, 12)}), 1.0);
  // The world's localisation_radius sets the radius.
  scene.params.extra["localisation_radius"] = 6;
  const agent::PlannerKit wide = kit_for(scene);
  EXPECT_NEAR(wide.context().uncertainty(wide.model(), ps), 1.0 / 6, 1e-12);
  // uncertainty_measure 1 restores the normalised histogram entropy.
  scene.params.extra["uncertainty_measure"] = 1;
  const agent::PlannerKit old = kit_for(scene);
  EXPECT_DOUBLE_EQ(old.context().uncertainty(old.model(), ps),
                   pomdp::normalized_entropy(old.model(), ps, {}, 0));
}

// A landmark with no free point (here buried in the wall block) is never proposed: aiming at
// its centre made every reference query to it an invalid-goal failure. The others keep their
// documented equal shares.
TEST(Targets, ALandmarkWithNoFreePointIsNeverProposed) {
  Field f;
  f.scene.regions.push_back(make_region(RegionKind::Landmark, {20, 4, 0.5}, {1, 1, 0.5}));
  f.free = testing::box_free_space(f.scene, 0.2);
  f.model = std::make_unique<scenarios::NavigationModel>(f.scene, f.free);
  ASSERT_FALSE(f.free.valid({20, 4, 0.5}));
  constexpr int kN = 20000;
  const TargetSampler t = f.sampler("uniform", {0.25, 0});
  Rng rng(3);
  std::vector<Eigen::Vector3d> out;
  std::array<double, 5> s{};
  for (int i = 0; i < kN; ++i) {
    t.sample(at(kRobot.x(), kRobot.y()), 0.0, rng, out);
    ASSERT_TRUE(f.free.valid(out[0])) << out[0].transpose();
    s[f.region_of(out[0])] += 1.0 / kN;
  }
  EXPECT_NEAR(s[0], 0.25, 0.015);
  for (int i = 1; i <= 3; ++i) EXPECT_NEAR(s[i], 0.25, 0.015) << "landmark " << i;
  EXPECT_EQ(s[4], 0);  // nothing in the buried landmark (region_of counts it as none)
}

// Without a world entry the radius is the model's own: ten steps for navigation (long slipping
// paths), two for Light-Dark and Drone Tag. On a real maze's two spawns 24 m apart the belief
// is fully unsure at the default.
TEST(Targets, TheDefaultLocalisationRadiusIsTheScenarios) {
  Scene maze = testing::small_maze();
  maze.params.extra.erase("localisation_radius");
  maze.params.step_size = 0.5;
  const pomdp::FreeSpace free = testing::box_free_space(maze);
  const auto nav = scenarios::make_model(maze, free);
  EXPECT_DOUBLE_EQ(pomdp::Uncertainty::for_model(*nav).radius, 5.0);
  std::vector<pomdp::State> split;
  for (int i = 0; i < 50; ++i) split.push_back(at(3, 1 + 0.01 * i));
  for (int i = 0; i < 50; ++i) split.push_back(at(3, 25 + 0.01 * i));
  maze.params.step_size = 1;
  const auto nav1 = scenarios::make_model(maze, free);
  EXPECT_DOUBLE_EQ(pomdp::Uncertainty::for_model(*nav1)(*nav1, split), 1.0);
  Scene ld = testing::lightdark();
  ld.params.extra.erase("localisation_radius");
  const auto light = scenarios::make_model(ld, testing::box_free_space(ld));
  EXPECT_DOUBLE_EQ(pomdp::Uncertainty::for_model(*light).radius, 2 * ld.params.step_size);
}

}  // namespace
}  // namespace ropras3::planner::heuristics
