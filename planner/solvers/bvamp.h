// BvampSolver: B-VAMP of the paper's comparison: the belief is maintained but no tree is
// searched. One particle is drawn from the belief, the sampling heuristic picks its targets,
// and the SBMP's macro action towards them is returned as it is.
#pragma once

#include <optional>

#include "planner/solvers/macro_sampler.h"
#include "planner/solvers/solver.h"

namespace ropras3::planner::solvers {

class BvampSolver final : public Solver {
 public:
  BvampSolver(const SolverContext& context, const SolverOptions& options);
  std::string name() const override { return "bvamp"; }
  Plan plan(const pomdp::ParticleBelief& belief, const Budget& budget, std::uint64_t seed) override;

 private:
  SolverContext context_;
  MacroSampler sampler_;
};

}  // namespace ropras3::planner::solvers
