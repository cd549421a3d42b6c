#include "planner/solvers/bvamp.h"

#include <stdexcept>

#include "planner/cpu_clock.h"

namespace ropras3::planner::solvers {
namespace {

const SolverContext& checked(const SolverContext& c) {
  if (!c.model || !c.sbmp || !c.targets)
    throw std::invalid_argument("bvamp: the context needs a model, an SBMP and a heuristic");
  return c;
}

}  // namespace

BvampSolver::BvampSolver(const SolverContext& context, const SolverOptions& options)
    : context_(checked(context)),
      sampler_(*context.model, *context.targets, context.sbmp, options.max_macro_steps) {}

Plan BvampSolver::plan(const pomdp::ParticleBelief& belief, const Budget& budget,
                       std::uint64_t seed) {
  const PlanClock clock;
  // One SBMP query, however long the budget: the budget only bounds it.
  const Deadline deadline = budget.deadline(clock);
  Rng rng(seed);
  Plan out;
  const double entropy =
      context_.targets->uses_entropy()
          ? context_.uncertainty(*context_.model, belief.particles(), belief.weights())
          : 0.0;
  out.action = sampler_.sample(belief.sample(rng), entropy, rng, out.stats, deadline);
  out.stats.simulations = 0;
  out.stats.root_actions = 1;
  out.stats.total_seconds = clock.cpu();
  out.stats.wall_seconds = clock.wall();
  return out;
}

}  // namespace ropras3::planner::solvers
