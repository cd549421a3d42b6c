// RRT-Connect through the MotionPlanner facade: paths re-validated by the scalar checker at a
// finer resolution, macro actions replayed step by step, determinism, failure within caps.
#include "planner/motion/motion_planner.h"

#include <gtest/gtest.h>

#include <thread>

#include "planner/motion/macro_action.h"
#include "planner/motion/rrt_connect.h"
#include "planner/motion/scalar_checker.h"
#include "tests/planner/scene_builder.h"

namespace ropras3::planner::motion {
namespace {

using Eigen::Vector3d;
using planner::testing::drones_problem;
using planner::testing::maze_problem;
using planner::testing::Problem;
using planner::testing::random3d_problem;

Vector3d centre_of(const std::vector<double>& q, int dims, double fixed_z, int robot = 0) {
  return {q[3 * robot], q[3 * robot + 1], dims == 2 ? fixed_z : q[3 * robot + 2]};
}

Vector3d point(std::span<const double> w, int dims, double fixed_z) {
  return {w[0], w[1], dims == 2 ? fixed_z : w[2]};
}

// Every edge is valid for the scalar checker at `resolution`.
void expect_path_valid(const PlanResult& r, const Scene& scene, const std::vector<double>& start,
                       const std::vector<double>& goal, double resolution) {
  ASSERT_TRUE(r.solved) << to_string(r.status);
  ASSERT_GE(r.waypoints(), 2);
  const ScalarChecker scalar(scene);
  const int d = r.dims;
  for (int i = 0; i < d; ++i) {
    EXPECT_EQ(r.waypoint(0)[i], start[i]);
    EXPECT_EQ(r.waypoint(r.waypoints() - 1)[i], goal[i]);
  }
  for (int i = 0; i + 1 < r.waypoints(); ++i) {
    if (d == 12) {
      EXPECT_TRUE(scalar.team_motion_valid(r.waypoint(i), r.waypoint(i + 1), resolution))
          << "edge " << i;
    } else {
      const double z = scene.robot.fixed_z;
      EXPECT_TRUE(scalar.motion_valid(point(r.waypoint(i), d, z), point(r.waypoint(i + 1), d, z),
                                      resolution))
          << "edge " << i;
    }
  }
}

// Replays the macro action from the start: every primitive step is valid in the discrete
// model, and a team never overlaps.
void expect_macro_valid(const PlanResult& r, const Scene& scene, const std::vector<double>& start,
                        double resolution, int max_steps) {
  const ScalarChecker scalar(scene);
  const int robots = r.macro.robots;
  ASSERT_LE(r.macro.steps(), max_steps);
  std::vector<Vector3d> pos;
  for (int k = 0; k < robots; ++k)
    pos.push_back(robots == 1 ? centre_of(start, r.dims, scene.robot.fixed_z)
                              : centre_of(start, 3, 0, k));
  for (int s = 0; s < r.macro.steps(); ++s) {
    for (int k = 0; k < robots; ++k) {
      const Move m = r.macro.at(s, k);
      ASSERT_LT(int(m), 2 * scene.robot.dims);
      const Vector3d to = pos[k] + move_delta(m, scene.params.step_size);
      ASSERT_TRUE(scalar.motion_valid(pos[k], to, resolution)) << "step " << s << " robot " << k;
      pos[k] = to;
    }
    if (robots > 1) {
      ASSERT_TRUE(scalar.valid_team(pos)) << "step " << s;
    }
  }
}

TEST(MotionPlanner, MazePathsAndMacroActionsAreValid) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Problem p = maze_problem(seed);
    RrtSettings settings;
    settings.max_seconds = 0;  // deterministic: the iteration cap only
    auto planner = MotionPlanner::create(p.scene, settings);
    ASSERT_EQ(planner->dims(), 2);
    Rng rng(seed);
    const PlanResult r = planner->plan(p.start, p.goal, rng, 400);
    const double res = planner->settings().resolution;
    expect_path_valid(r, p.scene, p.start, p.goal, res);
    expect_macro_valid(r, p.scene, p.start, res, 400);
    EXPECT_GT(r.macro.steps(), 90);  // corners to corners: at least 90 unit steps
    EXPECT_GT(r.states_checked, 0u);
  }
}

// RrtSettings::balance (grow the smaller tree, the default) searches differently from the trees
// in turn and gives valid paths and macro actions, the same for the same seed.
TEST(MotionPlanner, BalancedTreesGiveValidPathsAndSearchDifferently) {
  int differ = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Problem p = maze_problem(seed);
    RrtSettings settings;
    settings.max_seconds = 0;
    EXPECT_TRUE(settings.balance);
    settings.balance = false;
    auto plain = MotionPlanner::create(p.scene, settings);
    settings.balance = true;
    auto balanced = MotionPlanner::create(p.scene, settings);
    Rng r1(seed), r2(seed), r3(seed);
    const PlanResult a = balanced->plan(p.start, p.goal, r1, 400);
    const PlanResult b = balanced->plan(p.start, p.goal, r2, 400);
    const PlanResult c = plain->plan(p.start, p.goal, r3, 400);
    const double res = balanced->settings().resolution;
    expect_path_valid(a, p.scene, p.start, p.goal, res);
    expect_macro_valid(a, p.scene, p.start, res, 400);
    EXPECT_EQ(a.iterations, b.iterations);
    ASSERT_EQ(a.waypoints(), b.waypoints());
    for (int i = 0; i < a.waypoints(); ++i)
      for (int k = 0; k < a.dims; ++k) EXPECT_EQ(a.waypoint(i)[k], b.waypoint(i)[k]);
    differ += a.iterations != c.iterations;
  }
  EXPECT_GT(differ, 0);
}

TEST(MotionPlanner, GrownRobotMakesEdgesValidAtFinerResolution) {
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Problem p = random3d_problem(400, seed);
    RrtSettings settings;
    settings.max_seconds = 0;
    settings.resolution = 0.2;
    settings.margin = 0.1;  // half the resolution: the sampled edges cover the swept robot
    auto planner = MotionPlanner::create(p.scene, settings);
    Rng rng(seed);
    const PlanResult r = planner->plan(p.start, p.goal, rng, 100);
    if (!r.solved) continue;  // random scenes are not solvable by construction
    ++solved;
    expect_path_valid(r, p.scene, p.start, p.goal, 0.2 / 7);
    expect_macro_valid(r, p.scene, p.start, 0.2, 100);
  }
  // The checks above ran on real paths (all four are solved today).
  EXPECT_GE(solved, 3);
}

TEST(MotionPlanner, Random3DSolvesMostProblems) {
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const Problem p = random3d_problem(200, seed);
    RrtSettings settings;
    settings.max_seconds = 0;
    auto planner = MotionPlanner::create(p.scene, settings);
    Rng rng(seed);
    const PlanResult r = planner->plan(p.start, p.goal, rng, 60);
    if (!r.solved) continue;
    ++solved;
    expect_path_valid(r, p.scene, p.start, p.goal, planner->settings().resolution);
    expect_macro_valid(r, p.scene, p.start, planner->settings().resolution, 60);
  }
  EXPECT_GE(solved, 7);
}

TEST(MotionPlanner, DroneTeamPathsAndJointMacroActions) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Problem p = drones_problem(seed);
    RrtSettings settings;
    settings.max_seconds = 0;
    auto planner = MotionPlanner::create(p.scene, settings);
    ASSERT_EQ(planner->dims(), 12);
    ASSERT_EQ(planner->robots(), 4);
    Rng rng(seed);
    const PlanResult r = planner->plan(p.start, p.goal, rng, 80);
    expect_path_valid(r, p.scene, p.start, p.goal, planner->settings().resolution);
    expect_macro_valid(r, p.scene, p.start, planner->settings().resolution, 80);
    EXPECT_EQ(r.macro.robots, 4);
    EXPECT_GT(r.macro.steps(), 0);
  }
}

TEST(MotionPlanner, SingleDronePlannerInTeamScene) {
  const Problem p = drones_problem(9);
  auto planner = MotionPlanner::create_single(p.scene);
  ASSERT_EQ(planner->dims(), 3);
  Rng rng(3);
  const std::vector<double> start(p.start.begin(), p.start.begin() + 3);
  const std::vector<double> goal(p.goal.begin(), p.goal.begin() + 3);
  const PlanResult r = planner->plan(start, goal, rng, 200);
  expect_path_valid(r, p.scene, start, goal, planner->settings().resolution);
  expect_macro_valid(r, p.scene, start, planner->settings().resolution, 200);
  EXPECT_TRUE(r.macro_reaches_goal);
  const PlanResult same = [&] {
    Rng again(3);
    return planner->plan_point(Vector3d(start[0], start[1], start[2]),
                               Vector3d(goal[0], goal[1], goal[2]), again, 200);
  }();
  EXPECT_EQ(same.path, r.path);
}

TEST(MotionPlanner, SameSeedSamePath) {
  const Problem p = maze_problem(5);
  RrtSettings settings;
  settings.max_seconds = 0;
  auto planner = MotionPlanner::create(p.scene, settings);
  auto ws = planner->make_workspace();
  Rng a(42), b(42), c(43);
  const PlanResult ra = planner->plan(p.start, p.goal, a, 300, *ws);
  const PlanResult rb = planner->plan(p.start, p.goal, b, 300, *ws);
  const PlanResult rc = planner->plan(p.start, p.goal, c, 300, *ws);
  ASSERT_TRUE(ra.solved);
  EXPECT_EQ(ra.path, rb.path);
  EXPECT_EQ(ra.macro, rb.macro);
  EXPECT_EQ(ra.iterations, rb.iterations);
  EXPECT_NE(ra.path, rc.path);
}

TEST(MotionPlanner, ConcurrentPlansMatchSerialOnes) {
  const Problem p = maze_problem(6);
  RrtSettings settings;
  settings.max_seconds = 0;
  auto planner = MotionPlanner::create(p.scene, settings);
  std::vector<PlanResult> serial(4), parallel(4);
  for (int i = 0; i < 4; ++i) {
    Rng rng(100 + i);
    serial[i] = planner->plan(p.start, p.goal, rng, 200);
  }
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i)
    threads.emplace_back([&, i] {
      Rng rng(100 + i);
      parallel[i] = planner->plan(p.start, p.goal, rng, 200);
    });
  for (auto& t : threads) t.join();
  for (int i = 0; i < 4; ++i) EXPECT_EQ(serial[i].path, parallel[i].path) << i;
}

TEST(MotionPlanner, UnsolvableFailsWithinItsCaps) {
  Problem p = maze_problem(7);
  // Wall the goal cell in completely.
  Box cage;
  cage.center = {47.5, 47.5, 0.5};
  cage.half = {2.5, 2.5, 0.5};
  for (int side = 0; side < 4; ++side) {
    Box w = cage;
    const int axis = side / 2;
    w.center[axis] += (side % 2 ? -1 : 1) * 2;
    w.half[axis] = 0.2;
    p.scene.boxes.push_back(w);
  }
  RrtSettings settings;
  settings.max_seconds = 0;
  settings.max_iterations = 1500;
  settings.lattice_fallback = false;  // RRT-Connect alone (the lattice knows; see below)
  auto planner = MotionPlanner::create(p.scene, settings);
  Rng rng(1);
  const PlanResult r = planner->plan(p.start, p.goal, rng, 100);
  EXPECT_FALSE(r.solved);
  EXPECT_EQ(r.status, PlanStatus::IterationCap);
  EXPECT_EQ(r.iterations, 1500);
  EXPECT_TRUE(r.path.empty());
  EXPECT_EQ(r.macro.steps(), 0);

  settings.max_iterations = 1'000'000;
  settings.max_seconds = 0.02;
  auto timed = MotionPlanner::create(p.scene, settings);
  const PlanResult t = timed->plan(p.start, p.goal, rng, 100);
  EXPECT_FALSE(t.solved);
  EXPECT_TRUE(t.status == PlanStatus::TimeCap || t.status == PlanStatus::NodeCap)
      << to_string(t.status);

  const std::vector<double> inside_wall = {25, 0.1};
  const PlanResult bad = planner->plan(inside_wall, p.goal, rng, 10);
  EXPECT_EQ(bad.status, PlanStatus::InvalidStart);
}

TEST(MotionPlanner, TheLatticeFailsCutOffGoalsAtOnceAndSolvesWhatRrtGivesUpOn) {
  Problem p = maze_problem(7);
  RrtSettings settings;
  settings.max_seconds = 0;
  settings.max_iterations = 20;  // far too few for the maze: the lattice takes over
  auto planner = MotionPlanner::create(p.scene, settings);
  Rng rng(3);
  const PlanResult r = planner->plan(p.start, p.goal, rng, 400);
  EXPECT_TRUE(r.lattice);
  EXPECT_EQ(r.iterations, 20);
  expect_path_valid(r, p.scene, p.start, p.goal, planner->settings().resolution / 4);
  expect_macro_valid(r, p.scene, p.start, planner->settings().resolution, 400);
  EXPECT_TRUE(r.macro_reaches_goal);
  // The lattice path takes unit moves: the macro action follows it exactly.
  EXPECT_NEAR(double(r.macro.steps()), r.cost, 2.0) << "moves of 1 m, and the ends joined";

  // Wall the goal cell in: unreachable, found without a single iteration.
  testing::wall_in_goal_cell(p.scene);
  settings.max_iterations = 100000;
  auto caged = MotionPlanner::create(p.scene, settings);
  const PlanResult u = caged->plan(p.start, p.goal, rng, 100);
  EXPECT_FALSE(u.solved);
  EXPECT_EQ(u.status, PlanStatus::Unreachable) << to_string(u.status);
  EXPECT_EQ(u.iterations, 0);
  EXPECT_TRUE(u.path.empty());
}

// A workspace's deadline bounds one call whatever the settings allow: RRT-Connect alone, no
// clock cap, a goal walled in (the search could never end by itself).
TEST(MotionPlanner, AWorkspaceDeadlineBoundsOneCall) {
  Problem p = maze_problem(7);
  testing::wall_in_goal_cell(p.scene);
  RrtSettings settings;
  settings.max_seconds = 0;
  settings.max_iterations = 100'000'000;
  settings.max_nodes = 100'000;
  settings.lattice_fallback = false;
  auto planner = MotionPlanner::create(p.scene, settings);
  auto ws = planner->make_workspace();
  Rng rng(4);
  // Already passed: stopped at the first check, after 32 iterations.
  ws->deadline = now_seconds(PhaseClock::Wall) - 1;
  const PlanResult passed = planner->plan(p.start, p.goal, rng, 100, *ws);
  EXPECT_EQ(passed.status, PlanStatus::TimeCap) << to_string(passed.status);
  EXPECT_EQ(passed.iterations, 31);
  EXPECT_FALSE(passed.solved);
  // 20 ms from now: stopped by the deadline, well before the node cap.
  const double t0 = now_seconds(PhaseClock::Wall);
  ws->deadline = t0 + 0.02;
  const PlanResult soon = planner->plan(p.start, p.goal, rng, 100, *ws);
  EXPECT_EQ(soon.status, PlanStatus::TimeCap) << to_string(soon.status);
  EXPECT_GE(now_seconds(PhaseClock::Wall), t0 + 0.02);
  EXPECT_LT(soon.tree_nodes, 200'000);
  // No deadline: the same call runs on to a cap of its own (the node cap here).
  ws->deadline = 0;
  settings.max_nodes = 2000;
  auto small = MotionPlanner::create(p.scene, settings);
  auto ws_small = small->make_workspace();
  const PlanResult capped = small->plan(p.start, p.goal, rng, 100, *ws_small);
  EXPECT_EQ(capped.status, PlanStatus::NodeCap) << to_string(capped.status);
}

// The sample count RRT-Connect hands the checker for a step of its full range is the one the
// checker computes from the step's length, for every such step; where rounding could change
// the count there is none (-1).
template <int D>
int full_steps_checked(const ConfigSpace<D>& space, double range, double res, Rng& rng) {
  const int n = full_step_segments(space, range, res);
  if (n < 0) return n;
  for (int k = 0; k < 20000; ++k) {
    double a[D], b[D], q[D];
    space.sample(rng, a);
    space.sample(rng, b);
    if (ConfigSpace<D>::steer(a, b, range, q)) continue;  // reached: not a full step
    Vector3d va = Vector3d::Zero(), vq = Vector3d::Zero();
    for (int i = 0; i < D; ++i) {
      va[i] = a[i];
      vq[i] = q[i];
    }
    EXPECT_EQ(motion_segments((vq - va).norm(), res, "test"), n)
        << D << "-D, range " << range << ", resolution " << res;
  }
  return n;
}

TEST(RrtConnect, FullStepSegmentsAreEveryFullStepsCount) {
  Rng rng(11);
  ConfigSpace<2> maze;
  maze.lo = {0.3, 0.3};
  maze.hi = {49.7, 49.7};
  ConfigSpace<3> cube;
  cube.lo = {-10, -10, -10};
  cube.hi = {10, 10, 10};
  ConfigSpace<3> far;  // a small range in a space far from the origin
  far.lo = {1000, 1000, 0};
  far.hi = {1010, 1010, 10};
  int counted = 0;
  for (int t = 0; t < 40; ++t) {
    const double range = rng.uniform(0.5, 8), res = t % 2 ? 0.125 : rng.uniform(0.02, 0.2);
    counted += full_steps_checked(maze, range, res, rng) >= 0;
    counted += full_steps_checked(cube, range, res, rng) >= 0;
    counted += full_steps_checked(far, range / 4, res, rng) >= 0;
  }
  EXPECT_GT(counted, 100);  // most ranges have a count
  // A range of a whole number of resolutions, or a space of more than a million ranges: none.
  EXPECT_EQ(full_step_segments(cube, 5.0, 0.125), -1);
  EXPECT_EQ(full_step_segments(cube, 4.2, 0.125), 34);
  ConfigSpace<3> huge = cube;
  huge.hi[0] = 2e7;
  EXPECT_EQ(full_step_segments(huge, 4.2, 0.125), -1);
  EXPECT_EQ(full_step_segments(cube, 4.2, 0.0), -1);
}

// A workspace made by a planner of smaller trees is refused (its buffers would be written past
// their end), one of larger trees serves.
TEST(MotionPlanner, AWorkspaceTooSmallForThePlannersTreesIsRefused) {
  const Problem p = maze_problem(5);
  RrtSettings small_trees, large_trees;
  small_trees.max_nodes = 500;
  large_trees.max_nodes = 50'000;
  auto small = MotionPlanner::create(p.scene, small_trees);
  auto large = MotionPlanner::create(p.scene, large_trees);
  auto small_ws = small->make_workspace();
  auto large_ws = large->make_workspace();
  Rng rng(4);
  EXPECT_THROW(large->plan(p.start, p.goal, rng, 10, *small_ws), std::invalid_argument);
  Rng a(4), b(4);
  const PlanResult own = small->plan(p.start, p.goal, a, 10, *small_ws);
  const PlanResult lent = small->plan(p.start, p.goal, b, 10, *large_ws);
  EXPECT_EQ(lent.status, own.status);
  EXPECT_EQ(lent.path, own.path);
}

// A workspace times a plan's phases only when asked (PhaseClock::None, the default, reads no
// clock for them); the whole call's seconds are always measured, and the answer is the same.
TEST(MotionPlanner, PhasesAreTimedOnlyWhenAsked) {
  const Problem p = maze_problem(5);
  RrtSettings settings;
  settings.max_seconds = 0;
  auto planner = MotionPlanner::create(p.scene, settings);
  auto ws = planner->make_workspace();
  EXPECT_EQ(ws->clock, PhaseClock::None);
  Rng r1(9), r2(9);
  const PlanResult quiet = planner->plan(p.start, p.goal, r1, 10, *ws);
  ws->clock = PhaseClock::Wall;
  const PlanResult timed = planner->plan(p.start, p.goal, r2, 10, *ws);
  ASSERT_TRUE(quiet.solved);
  ASSERT_FALSE(quiet.straight);  // a search, a shortcut pass and a macro: three phases
  EXPECT_EQ(quiet.search_seconds, 0);
  EXPECT_EQ(quiet.simplify_seconds, 0);
  EXPECT_EQ(quiet.macro_seconds, 0);
  EXPECT_GT(quiet.seconds, 0);
  EXPECT_GT(timed.search_seconds, 0);
  EXPECT_GT(timed.simplify_seconds, 0);
  EXPECT_GT(timed.macro_seconds, 0);
  EXPECT_GE(timed.seconds, timed.search_seconds + timed.simplify_seconds + timed.macro_seconds);
  EXPECT_EQ(quiet.path, timed.path);
  EXPECT_EQ(quiet.macro, timed.macro);
}

// A walk whose steps are checked together (fashion_macro's batched passes, in scenes of the
// tree's few obstacles: unchecked in a clear box, else the chain of first choices at once)
// gives the same moves as the walk checked step by step, in open and walled scenes (and in a
// crowded one and without a broad phase, where it is checked step by step), for paths of a few
// waypoints; the clear box and blocked chains both come up often.
TEST(MacroAction, BatchedStepsMakeTheCheckedWalksMoves) {
  using planner::testing::drone_arena;
  using planner::testing::lightdark;
  using planner::testing::small_maze;
  const std::pair<const char*, Scene> scenes[] = {
      {"Light-Dark", lightdark()},
      {"Drone Tag arena", drone_arena()},
      {"small maze", small_maze()},
      {"maze problem", maze_problem(3).scene},
      {"Random3D-like", random3d_problem(300, 4).scene}};
  int trees = 0;
  for (const auto& [name, scene] : scenes) {
    const SimdChecker fast(scene), none(scene, SimdChecker::BroadPhase::None);
    const int dims = scene.robot.dims == 2 ? 2 : 3;
    const double z = scene.robot.fixed_z;
    MacroOptions o{scene.params.step_size, 10, 0.25 * scene.params.step_size};
    MacroOptions step_by_step = o;
    step_by_step.batched = false;
    Rng rng(77);
    int walks = 0, clear = 0, moves = 0, blocked = 0;
    trees += fast.broad_phase() == SimdChecker::BroadPhase::Tree;
    while (walks < 400) {
      std::vector<double> path;
      Vector3d lo = Vector3d::Constant(1e300), hi = -lo;
      const int points = 2 + int(rng.below(4));
      Vector3d p(rng.uniform(scene.bounds.lo.x(), scene.bounds.hi.x()),
                 rng.uniform(scene.bounds.lo.y(), scene.bounds.hi.y()),
                 rng.uniform(scene.bounds.lo.z(), scene.bounds.hi.z()));
      for (int i = 0; i < points; ++i) {
        // Waypoints a few moves apart (a box the walk can be clear in), now and then far.
        const double spread = o.step_size * (rng.bernoulli(0.8) ? 4 : 40);
        if (i > 0)
          for (int a = 0; a < 3; ++a) p[a] += rng.uniform(-spread, spread);
        if (dims == 2) p.z() = z;
        if (i == 0 && !fast.valid(p)) break;
        for (int a = 0; a < dims; ++a) path.push_back(p[a]);
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      if (int(path.size()) != points * dims) continue;
      ++walks;
      const Fashioned ref = fashion_macro(fast, path, dims, step_by_step);
      for (const SimdChecker* c : {&fast, &none}) {
        const Fashioned got = fashion_macro(*c, path, dims, o);
        ASSERT_EQ(got.action, ref.action) << name << ", walk " << walks;
        EXPECT_EQ(got.reached, ref.reached) << name << ", walk " << walks;
      }
      ASSERT_EQ(fashion_macro(none, path, dims, step_by_step).action, ref.action) << name;
      moves += ref.action.steps();
      // A walk stopped short, or turned from a first choice: the chain's prefix ends early.
      blocked += ref.action.steps() < o.max_steps && !ref.reached;
      // The box fashion_macro asks about (its comment): how often the unchecked walk ran.
      const Vector3d start(path[0], path[1], dims == 2 ? z : path[2]);
      const Vector3d flat(1, 1, dims == 2 ? 0 : 1);
      const Vector3d r = flat * (o.step_size * o.max_steps), h = flat * (0.5 * o.step_size);
      clear += fast.box_clear((lo - h).cwiseMax(start - r), (hi + h).cwiseMin(start + r));
    }
    EXPECT_GT(moves, walks) << name;  // walks of several moves, not empty ones
    EXPECT_LT(clear, walks) << name;
    if (fast.broad_phase() == SimdChecker::BroadPhase::Tree) {
      EXPECT_GT(clear, walks / 20) << name;
    }
    if (name != std::string("Light-Dark")) {
      EXPECT_GT(blocked, 0) << name;
    }
  }
  EXPECT_GE(trees, 3);  // the batched passes ran in most scenes
}

TEST(MotionPlanner, StepValidMatchesTheScalarChecker) {
  const Problem p = maze_problem(8);
  auto planner = MotionPlanner::create(p.scene);
  const ScalarChecker scalar(p.scene);
  Rng rng(2);
  const double res = planner->settings().resolution;
  for (int i = 0; i < 20000; ++i) {
    const Vector3d from(rng.uniform(0, 50), rng.uniform(0, 50), 0.5);
    const Vector3d to = from + move_delta(Move(rng.below(4)), 1.0);
    ASSERT_EQ(planner->step_valid(from, to), scalar.motion_valid(from, to, res));
    ASSERT_EQ(planner->valid(from), scalar.valid(from));
  }
}

TEST(MotionPlanner, RejectsBadInput) {
  const Problem p = maze_problem(1);
  auto planner = MotionPlanner::create(p.scene);
  Rng rng(1);
  const std::vector<double> three = {1, 2, 3};
  EXPECT_THROW(planner->plan(three, p.goal, rng, 10), std::invalid_argument);
  RrtSettings bad;
  bad.goal_bias = 2;
  EXPECT_THROW(MotionPlanner::create(p.scene, bad), std::invalid_argument);
  Scene team = p.scene;
  team.robot.count = 3;
  EXPECT_THROW(MotionPlanner::create(team), std::invalid_argument);
}

}  // namespace
}  // namespace ropras3::planner::motion
