// The problems of bench_motion: the committed worlds, loaded through sim::world::World, with
// the queries the planner itself asks in an episode, and the seeded synthetic scenes of the
// motion tests (tests/planner/scene_builder.h, the one place scenes are built in code) with
// random queries. Each query is classified trivial when
// the straight line start -> goal is free (our planner answers those without a search), so
// the two kinds are reported apart.
#pragma once

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "planner/agent/keepout.h"
#include "planner/agent/kit.h"
#include "planner/agent/motion_adapter.h"
#include "planner/motion/motion_planner.h"
#include "planner/motion/rrt_settings.h"
#include "planner/motion/scalar_checker.h"
#include "planner/motion/simd_checker.h"
#include "sim/scenarios/scenario.h"
#include "sim/world/world.h"
#include "tests/planner/scene_builder.h"

namespace bench {

using namespace ropras3;
namespace pm = planner::motion;

struct Query {
  int scene = 0;
  std::vector<double> start, goal;
  bool trivial = false;
};

struct ProblemSet {
  std::string name;
  std::string origin;                  // what the scenes and queries are
  std::vector<planner::Scene> scenes;  // as planned on (worlds: the danger keep-out scene)
  pm::RrtSettings settings;            // resolved on scenes[0]; every pairing uses its range
  std::vector<Query> queries;
  int recorded = 0;     // distinct planner queries recorded (worlds)
  int invalid = 0;      // queries with an invalid start or goal, left out
  bool single = false;  // plan one robot of the scene (Drone Tag's reference plans per drone)
  std::unique_ptr<pm::MotionPlanner> make(const planner::Scene& s,
                                          const pm::RrtSettings& rs) const {
    return single ? pm::MotionPlanner::create_single(s, rs) : pm::MotionPlanner::create(s, rs);
  }
};

inline std::vector<double> vec(const Eigen::Vector3d& p, int dims) {
  return std::vector<double>(p.data(), p.data() + dims);
}

// Splits queries into trivial and not (straight line free at the settings' resolution), keeps
// at most `hard` of the others and `easy` trivial ones, in a seeded random order.
inline void classify(ProblemSet& set, std::vector<Query> all, int hard, int easy,
                     std::uint64_t seed) {
  planner::Rng rng(seed);
  for (std::size_t i = all.size(); i > 1; --i) std::swap(all[i - 1], all[rng.below(i)]);
  std::vector<std::unique_ptr<pm::SimdChecker>> checkers;
  for (const auto& s : set.scenes) checkers.push_back(std::make_unique<pm::SimdChecker>(s));
  int n_hard = 0, n_easy = 0;
  for (Query& q : all) {
    const pm::SimdChecker& c = *checkers[q.scene];
    const int d = int(q.start.size());
    const double z = c.robot().fixed_z;
    const Eigen::Vector3d a(q.start[0], q.start[1], d == 2 ? z : q.start[2]);
    const Eigen::Vector3d b(q.goal[0], q.goal[1], d == 2 ? z : q.goal[2]);
    // A query with an invalid end fails at once for every planner: left out, and counted.
    if (d == 12 ? !c.team_valid(q.start) || !c.team_valid(q.goal) : !c.valid(a) || !c.valid(b)) {
      ++set.invalid;
      continue;
    }
    q.trivial = d == 12 ? c.team_motion_valid(q.start, q.goal, set.settings.resolution)
                        : c.motion_valid(a, b, set.settings.resolution);
    if (q.trivial ? n_easy >= easy : n_hard >= hard) continue;
    (q.trivial ? n_easy : n_hard)++;
    set.queries.push_back(q);
  }
}

// A committed world: the queries its reference policy receives in the first planning call of
// ROP-RaS3 (default heuristic, `sims` simulations) from the initial belief, for two seeds.
// The tree search simulates macro actions up to depth 8 below the root, so the starts spread
// far from the spawns, and the targets are the sampling heuristic's.
inline ProblemSet world_problem(const std::string& path, int hard, int easy, int sims) {
  const sim::world::World world = sim::world::World::load(path);
  // One episode's layout where the scenario draws one per episode (Light-Dark's light and
  // goal); the model copy the scenario moves its sites in is not needed here.
  planner::Rng layout(11);
  std::unique_ptr<mjModel, decltype(&mj_deleteModel)> copy(nullptr, mj_deleteModel);
  planner::Scene scene = sim::scenarios::of(world).draw_scene(world, layout, [&]() -> mjModel* {
    if (!copy) copy.reset(mj_copyModel(nullptr, world.model()));
    return copy.get();
  });
  // The derived settings: a world's rrt_* entries (Maze2D's, until they are dropped) are
  // ignored, so every world is planned as a new world would be.
  for (const char* entry : {"rrt_max_iterations", "rrt_range", "rrt_extend"})
    scene.params.extra.erase(entry);
  ProblemSet set;
  set.name = std::filesystem::path(path).stem().string();
  set.single = true;
  const planner::Scene keepout = planner::agent::keepout_scene(scene);
  set.scenes.push_back(keepout);
  std::shared_ptr<const pm::MotionPlanner> reference =
      pm::MotionPlanner::create_single(keepout, pm::reference_settings(scene));
  set.settings = reference->settings();
  const int dims = reference->dims();
  // Record every SBMP query while the planner plans as it does in an episode.
  std::vector<Query> all;
  std::map<std::vector<double>, int> seen;
  const planner::solvers::PlanFn real = planner::agent::rrt_plan_fn(reference);
  planner::solvers::PlanFn recording = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                           planner::Rng& rng, int max_steps,
                                           const planner::Deadline& deadline) {
    Query q{0, vec(a, dims), vec(b, dims), false};
    std::vector<double> key = q.start;
    key.insert(key.end(), q.goal.begin(), q.goal.end());
    if (seen.emplace(key, 0).second) all.push_back(q);
    return real(a, b, rng, max_steps, deadline);
  };
  auto model_space = pm::MotionPlanner::create_single(scene, pm::reference_settings(scene));
  const planner::agent::PlannerKit kit(
      scene, planner::agent::motion_free_space(std::move(model_space)), recording);
  for (std::uint64_t seed : {1, 2}) {
    planner::Rng rng(seed);
    auto belief = kit.initial_belief(1000, rng);
    auto solver = kit.make_solver("rop");
    solver->plan(belief, planner::solvers::Budget::sims(sims), seed);
  }
  set.recorded = int(all.size());
  set.origin = "committed world, the reference policy's queries in ROP-RaS3's first plan";
  classify(set, std::move(all), hard, easy, 5);
  return set;
}

// Synthetic scenes (5 seeds) with random valid queries at least `min_gap` apart (teams: each
// drone to its own random goal).
template <class Make>
ProblemSet synthetic_problem(const std::string& name, Make make, int hard, int easy,
                             double min_gap) {
  ProblemSet set;
  set.name = name;
  set.origin = "synthetic (tests/planner/scene_builder.h), random queries";
  std::vector<Query> all;
  for (int k = 0; k < 5; ++k) {
    const planner::testing::Problem p = make(std::uint64_t(k + 1));
    set.scenes.push_back(p.scene);
    auto planner = pm::MotionPlanner::create(p.scene);
    if (k == 0) set.settings = planner->settings();
    const int d = planner->dims();
    all.push_back({k, p.start, p.goal, false});
    planner::Rng rng(100 + k);
    std::vector<double> lo(d), hi(d);
    const planner::Scene& s = p.scene;
    for (int i = 0; i < d; ++i) {
      const int axis = d == 2 ? i : i % 3;
      lo[i] = s.bounds.lo[axis];
      hi[i] = s.bounds.hi[axis];
    }
    auto draw = [&] {
      std::vector<double> q(d);
      for (int tries = 0; tries < 10000; ++tries) {
        for (int i = 0; i < d; ++i) q[i] = rng.uniform(lo[i], hi[i]);
        if (planner->valid(q)) return q;
      }
      return p.start;
    };
    for (int n = 0; n < 3 * (hard + easy) / 5; ++n) {
      const std::vector<double> a = draw();
      std::vector<double> b = draw();
      for (int t = 0; t < 100 && pm::config_distance(a, b) < min_gap; ++t) b = draw();
      all.push_back({k, a, b, false});
    }
  }
  classify(set, std::move(all), hard, easy, 6);
  return set;
}

}  // namespace bench
