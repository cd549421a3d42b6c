// The planning deadline: a planning call's budget (thread CPU time) bounds every SBMP query made
// inside the call, and past it the solvers start no new one. Asserted on what the planner did
// (statuses, iteration counts, stopped queries), never on how long a call took.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>
#include <thread>

#include "planner/agent/kit.h"
#include "planner/agent/motion_adapter.h"
#include "planner/cpu_clock.h"
#include "planner/motion/motion_planner.h"
#include "planner/solvers/lattice_planner.h"
#include "tests/planner/scene_builder.h"

namespace ropras3::planner {
namespace {
using motion::MotionPlanner;
using motion::PlanResult;
using motion::PlanStatus;
using motion::RrtSettings;

void burn_cpu(double seconds) {
  const double t0 = thread_cpu_seconds();
  while (thread_cpu_seconds() - t0 < seconds) {
  }
}

TEST(Deadline, CountsTheThreadsCpuTimeNotWallTime) {
  Deadline none;
  EXPECT_FALSE(none.set());
  EXPECT_FALSE(none.passed());
  EXPECT_TRUE(Deadline::after(-1).passed());
  Deadline soon = Deadline::after(0.005);
  EXPECT_FALSE(soon.passed());
  // Asleep, the thread spends no CPU time: 30 ms of wall time do not reach a 5 ms deadline.
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_FALSE(soon.passed());
  burn_cpu(0.006);
  EXPECT_TRUE(soon.passed());
  EXPECT_TRUE(soon.passed()) << "once passed, stays passed";
}

// The maze problem's goal walled in, RRT-Connect alone with no cap of its own that would end
// the search soon: only a deadline stops it.
struct Unbounded {
  Unbounded() : p(testing::maze_problem(7)) {
    testing::wall_in_goal_cell(p.scene);
    settings.max_seconds = 0;
    settings.max_iterations = 100'000'000;
    settings.max_nodes = 100'000;
    settings.lattice_fallback = false;
  }
  testing::Problem p;
  RrtSettings settings;
};

TEST(PlanDeadline, StopsRrtConnectAsDeadline) {
  Unbounded u;
  auto planner = MotionPlanner::create(u.p.scene, u.settings);
  auto ws = planner->make_workspace();
  Rng rng(4);
  ws->budget = Deadline::after(-1);  // spent: stopped at the first check
  const PlanResult spent = planner->plan(u.p.start, u.p.goal, rng, 100, *ws);
  EXPECT_EQ(spent.status, PlanStatus::Deadline) << to_string(spent.status);
  EXPECT_EQ(spent.iterations, 31);
  EXPECT_FALSE(spent.solved);
  // 10 ms of CPU time: stopped by it, long before the node cap (100 000 nodes).
  ws->budget = Deadline::after(0.01);
  const PlanResult soon = planner->plan(u.p.start, u.p.goal, rng, 100, *ws);
  EXPECT_EQ(soon.status, PlanStatus::Deadline) << to_string(soon.status);
  EXPECT_LT(soon.tree_nodes, 100'000);
  // The pooled call the reference policy makes takes it as well.
  const Eigen::Vector3d start(u.p.start[0], u.p.start[1], 0.5), goal(47.5, 47.5, 0.5);
  const PlanResult pooled = planner->plan_point(start, goal, rng, 100, Deadline::after(-1));
  EXPECT_EQ(pooled.status, PlanStatus::Deadline) << to_string(pooled.status);
  EXPECT_EQ(pooled.iterations, 31);
}

TEST(PlanDeadline, ASpentBudgetSkipsTheLatticeFallback) {
  const testing::Problem p = testing::maze_problem(7);
  RrtSettings settings;
  settings.max_seconds = 0;
  settings.max_iterations = 20;  // too few: the lattice would take over
  auto planner = MotionPlanner::create(p.scene, settings);
  auto ws = planner->make_workspace();
  Rng rng(3);
  const PlanResult free_run = planner->plan(p.start, p.goal, rng, 400, *ws);
  ASSERT_TRUE(free_run.lattice);
  settings.max_iterations = 100'000'000;
  auto long_run = MotionPlanner::create(p.scene, settings);
  auto ws2 = long_run->make_workspace();
  ws2->budget = Deadline::after(-1);
  const PlanResult r = long_run->plan(p.start, p.goal, rng, 400, *ws2);
  EXPECT_EQ(r.status, PlanStatus::Deadline) << to_string(r.status);
  EXPECT_FALSE(r.lattice);
  EXPECT_FALSE(r.solved);
}

TEST(PlanDeadline, TheLatticePlannerStopsToo) {
  const Scene scene = testing::small_maze();
  const solvers::PlanFn plan = solvers::lattice_plan_fn(scene, testing::box_free_space(scene));
  Rng rng(3);
  // Around the wall: more than 64 expansions.
  const solvers::SbmpResult open = plan({9, 5, 0.5}, {11, 5, 0.5}, rng, 1000, {});
  EXPECT_TRUE(open.solved);
  const solvers::SbmpResult r = plan({9, 5, 0.5}, {11, 5, 0.5}, rng, 1000, Deadline::after(-1));
  EXPECT_TRUE(r.stopped);
  EXPECT_FALSE(r.solved);
}

// The solvers in the small maze, the reference planner told the wall's gap is closed (the model
// still moves through it): every query from the left half to a target on the right searches
// until something stops it. With the deadline wired, the first such query runs to the plan's
// budget and is stopped there, and no further query is started: exactly one stopped query per
// plan. Unwired, that query would run to the node cap (seconds) and the next ones too.
class SolverDeadline : public ::testing::TestWithParam<std::string> {};

TEST_P(SolverDeadline, OneQueryRunsToTheBudgetAndNoneStartsAfterIt) {
  const Scene scene = testing::small_maze();
  Scene closed = scene;
  closed.boxes.push_back(testing::make_box({10, 16.75, 0.5}, {0.5, 3.4, 0.5}));
  Unbounded u;  // its settings: no cap but the deadline
  std::shared_ptr<const MotionPlanner> reference = MotionPlanner::create_single(closed, u.settings);
  agent::KitOptions ko;
  ko.heuristic = "uniform";  // targets anywhere: half of them beyond the wall
  const agent::PlannerKit kit(scene, testing::box_free_space(scene), agent::rrt_plan_fn(reference),
                              ko);
  Rng rng(5);
  const pomdp::ParticleBelief belief = kit.initial_belief(200, rng);
  auto solver = kit.make_solver(GetParam());
  // The tree solvers meet a query across the wall in every plan; B-VAMP's one query crosses
  // it in some plans (its target beyond the wall) and is then the one stopped.
  const bool tree = GetParam() != "bvamp";
  std::int64_t stopped = 0;
  std::uint64_t stopped_seed = 0;
  for (std::uint64_t seed = 1; seed <= (tree ? 2 : 10); ++seed) {
    const solvers::Plan p = solver->plan(belief, solvers::Budget::time(0.02), seed);
    EXPECT_GT(p.action.steps(), 0);
    if (tree) {
      EXPECT_EQ(p.stats.sbmp_stopped, 1) << GetParam() << " seed " << seed;
    }
    EXPECT_LE(p.stats.sbmp_stopped, 1) << GetParam() << " seed " << seed;
    EXPECT_GE(p.stats.sbmp_failures, p.stats.sbmp_stopped);
    stopped += p.stats.sbmp_stopped;
    if (p.stats.sbmp_stopped > 0) stopped_seed = seed;
  }
  ASSERT_GE(stopped, 1) << GetParam();
  // A simulation budget's CPU cap is its deadline.
  solvers::Budget sims = solvers::Budget::sims(1'000'000);
  sims.cap_seconds = 0.02;
  const solvers::Plan capped = solver->plan(belief, sims, stopped_seed);
  EXPECT_EQ(capped.stats.sbmp_stopped, 1) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Sbmp, SolverDeadline, ::testing::Values("rop", "rpomcp", "bvamp"));

}  // namespace
}  // namespace ropras3::planner
