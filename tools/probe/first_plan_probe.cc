// A probe for issue 12: ROP-RaS3's first plan in a world from its initial belief (the Figure 1(b)
// maze's is split over the two spawns). Per root macro action it prints the tree's visits and Q,
// and, over 400 belief draws, the macro action's reward plus the leaf value after it, apart for
// the particles north and south of y = 25 (the maze's two spawns), with the share that end in a
// danger zone. planner/README.md (2026-12-23/24) reads its output. Not part of the build:
// first_plan_probe.sh compiles it against build/'s libraries.
// Usage: first_plan_probe WORLD.xml [SIMS] [NAME VALUE ...]   (NAME VALUE: <custom> overrides)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "planner/agent/kit.h"
#include "planner/solvers/rop.h"
#include "sim/experiment/world_planning.h"
#include "sim/world/world.h"

using namespace ropras3;
using namespace ropras3::planner;

namespace {

std::string moves_of(const MacroAction& a) {
  std::string out;
  for (Move m : a.moves) out += move_name(m);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s WORLD.xml [SIMS] [NAME VALUE ...]\n", argv[0]);
    return 2;
  }
  const long sims = argc > 2 ? std::atol(argv[2]) : 200;
  std::map<std::string, double> overrides;
  for (int i = 3; i + 1 < argc; i += 2) overrides[argv[i]] = std::atof(argv[i + 1]);
  const auto world = sim::world::World::load(argv[1], overrides);
  const sim::experiment::WorldPlanning planning(world);
  const agent::PlannerKit kit(world.scene(), planning.free(), planning.sbmp());
  const pomdp::Model& model = kit.model();
  for (int seed = 1; seed <= 4; ++seed) {
    Rng rng{std::uint64_t(seed)};
    const auto belief = kit.initial_belief(1000, rng);
    auto solver = kit.make_solver("rop");
    const auto* rop = dynamic_cast<const solvers::RefSolver*>(solver.get());
    const auto plan = solver->plan(belief, solvers::Budget::sims(sims), 100 + seed);
    const auto& tree = rop->tree();
    std::printf("seed %d: chose %s, root V %.1f\n", seed, moves_of(plan.action).c_str(),
                tree.history(0).V);
    for (int a : tree.history(0).actions) {
      const auto& an = tree.action(a);
      double ret[2] = {0, 0}, danger[2] = {0, 0};
      int count[2] = {0, 0};
      Rng draws(7);
      for (int k = 0; k < 400; ++k) {
        const pomdp::State& s = belief.sample(draws);
        const int north = model.robot_position(s, 0).y() > 25;
        const pomdp::MacroStep ms = model.step_macro(s, an.action, draws);
        double v = ms.reward;
        if (!ms.next.terminal)
          v +=
              std::pow(model.discount(), ms.steps) * kit.context().value->value(ms.next, {}, draws);
        else if (ms.reward < 0)
          danger[north] += 1;
        ret[north] += v;
        count[north] += 1;
      }
      std::printf(
          "  %-12s N %5ld Q %7.1f | south: %6.1f, danger %.2f | north: %6.1f, danger %.2f\n",
          moves_of(an.action).c_str(), long(an.n), tree.q(a), ret[0] / std::max(1, count[0]),
          danger[0] / std::max(1, count[0]), ret[1] / std::max(1, count[1]),
          danger[1] / std::max(1, count[1]));
    }
  }
}
