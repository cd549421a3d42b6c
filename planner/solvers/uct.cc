#include "planner/solvers/uct.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "planner/cpu_clock.h"
#include "planner/solvers/node_particles.h"

namespace ropras3::planner::solvers {

UctSolver::UctSolver(const SolverContext& context, const SolverOptions& options, Actions actions)
    : context_(context), options_(options), actions_(actions) {
  if (!context_.model || !context_.value)
    throw std::invalid_argument("solver: the context needs a model and a value heuristic");
  const pomdp::Model& model = *context_.model;
  if (actions_ == Actions::SbmpMacro) {
    if (!context_.sbmp || !context_.targets)
      throw std::invalid_argument("rpomcp: the context needs an SBMP and a sampling heuristic");
    sampler_.emplace(model, *context_.targets, context_.sbmp, options_.max_macro_steps);
    depth_ = options_.depth;
  } else {
    depth_ = options_.primitive_depth;
    // Every joint primitive action (moves_per_robot ^ robots of them).
    const int per = model.moves_per_robot(), robots = model.robots();
    int total = 1;
    for (int i = 0; i < robots; ++i) total *= per;
    for (int code = 0; code < total; ++code) {
      MacroAction a;
      a.robots = robots;
      for (int i = 0, c = code; i < robots; ++i, c /= per) a.moves.push_back(Move(c % per));
      primitive_.push_back(std::move(a));
    }
  }
  c_ = exploration_constant(options_, model);
}

void UctSolver::ActionNode::reset() {
  action.robots = 1;
  empty_keeping_small(action.moves, kKeepMoves);
  n = 0;
  q = 0;
  empty_keeping_small(children, kKeepEdges);
}

void UctSolver::HistoryNode::reset() {
  depth = 0;
  n = 0;
  expanded = false;
  first_untried = 0;
  empty_keeping_small(actions, kKeepEdges);
  empty_keeping_small(particles, kKeepParticles);
  particles_reached = 0;
  entropy = 0;
  entropy_particles = 0;
}

void UctSolver::expand(int h, const pomdp::State& s) {
  histories_[h].expanded = true;
  auto add = [&](MacroAction a) {
    for (int id : histories_[h].actions)
      if (action_nodes_[id].action == a) return;
    action_nodes_.push().action = std::move(a);
    histories_[h].actions.push_back(int(action_nodes_.size()) - 1);
  };
  if (actions_ == Actions::Primitive) {
    histories_[h].first_untried = rng_.below(primitive_.size());
    return;
  }
  HistoryNode& hn = histories_[h];
  if (context_.targets->uses_entropy() && h != 0 && hn.particles.size() >= kUncertaintyParticles)
    hn.entropy = context_.uncertainty(*context_.model, hn.particles);
  const double entropy = hn.entropy;
  for (int i = 0; i < options_.rpomcp_actions; ++i) {
    // Past the plan's deadline no further SBMP query is started: the node keeps what it has
    // (at least one macro action). Only the root can meet this (a new node below it is not
    // expanded past the deadline, see simulate()).
    if (i > 0 && deadline_.passed()) break;
    const auto& ps = histories_[h].particles;
    const pomdp::State from = i == 0       ? s
                              : h == 0     ? belief_->sample(rng_)
                              : ps.empty() ? s
                                           : ps[rng_.below(ps.size())];
    add(sampler_->sample(from, entropy, rng_, stats_, deadline_));
  }
}

double UctSolver::node_uncertainty(int h) {
  HistoryNode& hn = histories_[h];
  const std::size_t k = hn.particles_reached;
  if (h != 0 && uncertainty_due(k, hn.entropy_particles)) {
    hn.entropy = context_.uncertainty(*context_.model, hn.particles);
    hn.entropy_particles = k;
  }
  return hn.entropy;
}

double UctSolver::leaf_value(int h, const pomdp::State& s) {
  const heuristics::ValueHeuristic& value = *context_.value;
  if (!value.reads_uncertainty()) return value.value(s, rng_);
  return value.value(s, histories_[h].particles, node_uncertainty(h), rng_);
}

int UctSolver::ucb(int h) {
  if (actions_ == Actions::Primitive && histories_[h].actions.size() < primitive_.size()) {
    HistoryNode& hn = histories_[h];
    action_nodes_.push().action =
        primitive_[(hn.first_untried + hn.actions.size()) % primitive_.size()];
    hn.actions.push_back(int(action_nodes_.size()) - 1);
    return hn.actions.back();
  }
  const HistoryNode& hn = histories_[h];
  int best = hn.actions.front();
  double best_score = -std::numeric_limits<double>::infinity();
  const double logn = std::log(double(std::max<std::int64_t>(hn.n, 1)));
  for (int id : hn.actions) {
    const ActionNode& an = action_nodes_[id];
    const double score = an.n == 0 ? std::numeric_limits<double>::infinity()
                                   : an.q + c_ * std::sqrt(logn / double(an.n));
    if (score > best_score) best_score = score, best = id;
  }
  return best;
}

double UctSolver::simulate(int h, const pomdp::State& s) {
  const pomdp::Model& model = *context_.model;
  const int depth = histories_[h].depth;
  stats_.depth_reached = std::max(stats_.depth_reached, depth);
  if (s.terminal) return 0;
  if (depth > depth_) return leaf_value(h, s);
  if (!histories_[h].expanded) {
    // R-POMCP past the plan's deadline: a new node is valued without its SBMP queries.
    const bool skip = h != 0 && actions_ == Actions::SbmpMacro && deadline_.passed();
    if (!skip) expand(h, s);
    if (h != 0) {
      // A new node: its value estimate stands in for the rollout.
      histories_[h].n += 1;
      return leaf_value(h, s);
    }
  }
  const int a = ucb(h);
  const pomdp::MacroStep ms = model.step_macro(s, action_nodes_[a].action, rng_);
  int child = -1;
  for (const auto& [k, id] : action_nodes_[a].children)
    if (k == ms.key) child = id;
  if (child < 0) {
    // A leaf value that reads the uncertainty gets the parent's as it now is, and takes a
    // reading as localising (as ROP-RaS3 does).
    const double entropy = !context_.value->reads_uncertainty() ? histories_[h].entropy
                           : ms.last_reading.reading            ? 0.0
                                                                : node_uncertainty(h);
    HistoryNode& hn = histories_.push();
    hn.depth = depth + 1;
    hn.entropy = entropy;
    child = int(histories_.size()) - 1;
    action_nodes_[a].children.emplace_back(ms.key, child);
  }
  HistoryNode& node = histories_[child];
  keep_particle(node.particles, node.particles_reached, ms.next, rng_);
  const double g = std::pow(model.discount(), double(ms.steps));
  const double ret = ms.reward + g * simulate(child, ms.next);
  histories_[h].n += 1;
  ActionNode& an = action_nodes_[a];
  an.n += 1;
  an.q += (ret - an.q) / double(an.n);
  return ret;
}

Plan UctSolver::plan(const pomdp::ParticleBelief& belief, const Budget& budget,
                     std::uint64_t seed) {
  const PlanClock clock;
  if (budget.seconds <= 0 && budget.simulations <= 0)
    throw std::invalid_argument("solver: the budget needs seconds > 0 or simulations > 0");
  rng_ = Rng(seed);
  stats_ = {};
  histories_.clear();
  histories_.push();
  action_nodes_.clear();
  belief_ = &belief;
  deadline_ = budget.deadline(clock);
  if ((actions_ == Actions::SbmpMacro && context_.targets->uses_entropy()) ||
      context_.value->reads_uncertainty())
    histories_[0].entropy =
        context_.uncertainty(*context_.model, belief.particles(), belief.weights());
  while (true) {
    if (budget.simulations > 0 && stats_.simulations >= budget.simulations) break;
    const double cpu = clock.cpu();
    if (budget.seconds > 0 && cpu >= budget.seconds) break;
    if (budget.capped(cpu)) {
      stats_.capped = true;
      break;
    }
    simulate(0, belief.sample(rng_));
    ++stats_.simulations;
  }
  if (!histories_[0].expanded) expand(0, belief.sample(rng_));
  if (histories_[0].actions.empty()) ucb(0);
  Plan out;
  int best = -1;
  for (int id : histories_[0].actions) {
    const ActionNode& an = action_nodes_[id];
    if (an.n == 0) continue;
    if (best < 0 || an.q > action_nodes_[best].q) best = id;
  }
  if (best < 0) best = histories_[0].actions.front();
  out.action = action_nodes_[best].action;
  stats_.tree_nodes = std::int64_t(histories_.size() + action_nodes_.size());
  stats_.root_actions = int(histories_[0].actions.size());
  stats_.root_value = action_nodes_[best].q;
  stats_.total_seconds = clock.cpu();
  stats_.wall_seconds = clock.wall();
  out.stats = stats_;
  belief_ = nullptr;
  return out;
}

}  // namespace ropras3::planner::solvers
