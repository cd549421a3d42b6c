#include <fmt/format.h>

#include <stdexcept>

#include "planner/solvers/bvamp.h"
#include "planner/solvers/rop.h"
#include "planner/solvers/solver.h"
#include "planner/solvers/uct.h"

namespace ropras3::planner::solvers {

const std::vector<std::string>& solver_names() {
  static const std::vector<std::string> names{"rop", "bvamp", "refbasic", "pomcp", "rpomcp"};
  return names;
}

std::unique_ptr<Solver> make_solver(const std::string& name, const SolverContext& context,
                                    const SolverOptions& options) {
  if (name == "rop")
    return std::make_unique<RefSolver>(context, options, RefSolver::Reference::Sbmp);
  if (name == "refbasic")
    return std::make_unique<RefSolver>(context, options, RefSolver::Reference::UniformPrimitive);
  if (name == "bvamp") return std::make_unique<BvampSolver>(context, options);
  if (name == "pomcp")
    return std::make_unique<UctSolver>(context, options, UctSolver::Actions::Primitive);
  if (name == "rpomcp")
    return std::make_unique<UctSolver>(context, options, UctSolver::Actions::SbmpMacro);
  throw std::invalid_argument(
      fmt::format("unknown solver \"{}\" (valid: {})", name, fmt::join(solver_names(), ", ")));
}

}  // namespace ropras3::planner::solvers
