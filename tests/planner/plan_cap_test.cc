// A simulation budget cannot run a planning call for ever: the CPU cap (Budget::cap_seconds)
// stops it and the plan says so; an uncapped call never says so, and a time budget is its own
// bound (issue 18: "bound every planning call").
#include <gtest/gtest.h>

#include "planner/agent/kit.h"
#include "planner/cpu_clock.h"
#include "planner/solvers/lattice_planner.h"
#include "tests/planner/scene_builder.h"

namespace ropras3::planner::solvers {
namespace {

TEST(PlanCap, StopsASimulationBudgetThatWouldRunOn) {
  const Scene scene = testing::small_maze();
  const pomdp::FreeSpace free = testing::box_free_space(scene, 0.2);
  const agent::PlannerKit kit(scene, free, lattice_plan_fn(scene, free), {});
  Rng rng(3);
  const pomdp::ParticleBelief belief = kit.initial_belief(100, rng);
  for (const std::string name : {"rop", "pomcp", "rpomcp", "refbasic"}) {
    SCOPED_TRACE(name);
    auto solver = kit.make_solver(name);
    Budget endless = Budget::sims(std::int64_t(1) << 50);
    EXPECT_EQ(endless.cap_seconds, kPlanCapSeconds) << "every budget is capped by default";
    endless.cap_seconds = 0.05;
    const PlanClock clock;
    const Plan p = solver->plan(belief, endless, 9);
    EXPECT_TRUE(p.stats.capped);
    EXPECT_GE(clock.cpu(), 0.05);
    EXPECT_LT(clock.cpu(), 2.0);
    EXPECT_GT(p.action.steps(), 0) << "a capped call still plans";
    const Plan q = solver->plan(belief, Budget::sims(20), 9);
    EXPECT_FALSE(q.stats.capped);
    EXPECT_EQ(q.stats.simulations, 20);
  }
}

TEST(PlanCap, ATimeBudgetLongerThanTheCapIsKept) {
  Budget b = Budget::time(120);
  b.cap_seconds = 60;
  EXPECT_FALSE(b.capped(90)) << "--budget 120 is not cut to the cap";
  EXPECT_TRUE(Budget::sims(10).capped(kPlanCapSeconds));
}

}  // namespace
}  // namespace ropras3::planner::solvers
