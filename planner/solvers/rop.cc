#include "planner/solvers/rop.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "planner/cpu_clock.h"
#include "planner/solvers/node_particles.h"

namespace ropras3::planner::solvers {
namespace {

MacroAction random_primitive(const pomdp::Model& model, Rng& rng) {
  MacroAction a;
  a.robots = model.robots();
  for (int i = 0; i < a.robots; ++i)
    a.moves.push_back(Move(rng.below(std::uint64_t(model.moves_per_robot()))));
  return a;
}

}  // namespace

RefSolver::RefSolver(const SolverContext& context, const SolverOptions& options,
                     Reference reference)
    : context_(context),
      options_(options),
      reference_(reference),
      tree_(options.eta, options.soft_backup_visits,
            reference == Reference::Sbmp && options.mean_backup, options.mean_backup_visits),
      depth_(reference == Reference::Sbmp ? options.depth : options.primitive_depth) {
  if (!context_.model || !context_.value)
    throw std::invalid_argument("solver: the context needs a model and a value heuristic");
  if (reference_ == Reference::Sbmp) {
    if (!context_.sbmp || !context_.targets)
      throw std::invalid_argument("rop: the context needs an SBMP and a sampling heuristic");
    sampler_.emplace(*context_.model, *context_.targets, context_.sbmp, options_.max_macro_steps,
                     options_.contact_macro_prob);
  }
  if (!(options_.eta > 0)) throw std::invalid_argument("solver: eta must be positive");
  ucb_c_ = exploration_constant(options_, *context_.model);
}

double RefSolver::node_entropy(int h) {
  if (h == 0) return root_entropy_;
  RefHistoryNode& n = tree_.history(h);
  const std::size_t k = n.particles_reached;
  if (uncertainty_due(k, n.entropy_particles)) {
    n.entropy = context_.uncertainty(*context_.model, n.particles);
    n.entropy_particles = k;
  }
  return n.entropy;
}

int RefSolver::select_action(int h, const pomdp::State& s) {
  const pomdp::Model& model = *context_.model;
  const std::int64_t n = tree_.history(h).n;
  const std::size_t children = tree_.history(h).actions.size();
  const double cap = std::ceil(options_.pw_beta *
                               std::pow(double(std::max<std::int64_t>(n, 1)), options_.pw_alpha));
  // Ref-Basic's reference is a finite uniform distribution: sample it every time (an equal
  // proposal reuses its child, so the children are the distinct primitive actions drawn).
  const bool afresh =
      reference_ == Reference::UniformPrimitive || !options_.widening || double(children) < cap;
  // Past the plan's deadline no new SBMP query is started (one could take milliseconds): an
  // existing macro action is drawn as at the widening cap, or, at a node with none, -1 (the
  // caller values the node as a leaf). Only the last simulation of a plan meets this.
  if (afresh && reference_ == Reference::Sbmp && deadline_.passed()) {
    if (children == 0) return -1;
  } else if (afresh) {
    MacroAction a;
    if (reference_ == Reference::Sbmp) {
      std::optional<MacroAction> push;
      if (options_.aimed_push_prob > 0 && rng_.bernoulli(options_.aimed_push_prob))
        push = aimed_push(h);
      if (push) {
        a = std::move(*push);
      } else {
        const double entropy = context_.targets->uses_entropy() ? node_entropy(h) : 0.0;
        a = sampler_->sample(s, entropy, rng_, stats_, deadline_);
      }
    } else {
      a = random_primitive(model, rng_);
    }
    if (const int existing = tree_.find_action(h, a); existing >= 0) {
      tree_.action(existing).ref_weight += 1;
      return existing;
    }
    const double gk = std::pow(model.discount(), double(a.steps()));
    const int id = tree_.add_action(h, std::move(a), gk);
    tree_.action(id).ref_weight = 1;
    if (reference_ == Reference::Sbmp && options_.action_probes > 0) probe_action(h, id);
    return id;
  }
  if (options_.value_visits) return ucb_action(h);
  // At the widening cap: an existing macro action, in proportion to its reference weight.
  double total = 0;
  for (int a : tree_.history(h).actions) total += tree_.action(a).ref_weight;
  double u = rng_.uniform() * total;
  for (int a : tree_.history(h).actions)
    if ((u -= tree_.action(a).ref_weight) <= 0) return a;
  return tree_.history(h).actions.back();
}

int RefSolver::ucb_action(int h) const {
  const RefHistoryNode& hn = tree_.history(h);
  const double logn = std::log(double(std::max<std::int64_t>(hn.n, 1)));
  int best = hn.actions.front();
  double best_score = -std::numeric_limits<double>::infinity();
  for (int a : hn.actions) {
    const RefActionNode& an = tree_.action(a);
    if (an.n == 0) return a;  // an action not yet simulated is tried first
    const double score = tree_.q(a) + ucb_c_ * std::sqrt(logn / double(an.n));
    if (score > best_score) best = a, best_score = score;
  }
  return best;
}

std::optional<MacroAction> RefSolver::aimed_push(int h) {
  // A fixed number of draws from the history's belief (the root's weighted one, a node's kept
  // particles), so the push's cost does not grow with the node's visits.
  constexpr std::size_t kDraws = 64;
  const auto& kept = tree_.history(h).particles;
  if (h != 0 && kept.size() < MacroSampler::kMinPushParticles) return std::nullopt;
  push_draws_.clear();
  for (std::size_t i = 0; i < kDraws; ++i) push_draws_.push_back(history_particle(h));
  return sampler_->aimed_push(push_draws_, rng_);
}

const pomdp::State& RefSolver::macro_start(int h, const pomdp::State& s) {
  if (!options_.macro_from_history || reference_ != Reference::Sbmp) return s;
  const pomdp::State& other = history_particle(h);
  return other.terminal ? s : other;
}

const pomdp::State& RefSolver::history_particle(int h) {
  if (h == 0) return belief_->sample(rng_);
  const auto& ps = tree_.history(h).particles;
  return ps[rng_.below(ps.size())];
}

double RefSolver::leaf_value(const pomdp::State& s, std::span<const pomdp::State> particles,
                             double uncertainty) {
  double v = context_.value->reads_uncertainty()
                 ? context_.value->value(s, particles, uncertainty, rng_)
                 : context_.value->value(s, particles, rng_);
  if (options_.leaf_entropy_weight > 0)
    v -= options_.leaf_entropy_weight * uncertainty * std::abs(v);
  return v;
}

double RefSolver::leaf_uncertainty(int h) {
  const bool read = context_.value->reads_uncertainty() || options_.leaf_entropy_weight > 0;
  return read ? node_entropy(h) : 0.0;
}

double RefSolver::leaf(int h, const pomdp::State& s, bool new_node) {
  const double v = leaf_value(s, tree_.history(h).particles, leaf_uncertainty(h));
  return new_node ? tree_.record_new_leaf(h, v) : tree_.record_leaf(h, v);
}

void RefSolver::probe_action(int h, int a) {
  const pomdp::Model& model = *context_.model;
  const double parent_entropy = leaf_uncertainty(h);
  double sum = 0;
  for (int i = 0; i < options_.action_probes; ++i) {
    const pomdp::State& s = history_particle(h);
    if (s.terminal) continue;  // worth 0, as Simulate values a terminal history
    const pomdp::MacroStep ms = model.step_macro(s, tree_.action(a).action, rng_);
    double v = ms.reward;
    if (!ms.next.terminal) {
      // Valued as the child history would be at its first leaf visit: the parent's particles
      // and uncertainty, none after a reading (simulate's inheritance rule).
      const double u = ms.last_reading.reading ? 0.0 : parent_entropy;
      v += tree_.action(a).discount_k * leaf_value(ms.next, tree_.history(h).particles, u);
    }
    sum += v;
  }
  RefActionNode& an = tree_.action(a);
  an.prior_q = sum / double(options_.action_probes);
  an.prior_n = options_.action_probe_visits > 0 ? options_.action_probe_visits
                                                : double(options_.action_probes);
}

double RefSolver::simulate(int h) {
  const pomdp::Model& model = *context_.model;
  pomdp::State s = history_particle(h);
  const int depth = tree_.history(h).depth;
  stats_.depth_reached = std::max(stats_.depth_reached, depth);
  if (s.terminal) return tree_.record_leaf(h, 0.0);
  if (depth > depth_) return leaf(h, s);
  if (options_.new_node_leaf && h != 0 && tree_.history(h).n == 0) return leaf(h, s, true);
  const int a = select_action(h, macro_start(h, s));
  if (a < 0) return leaf(h, s);  // past the deadline, at a node with no macro action yet
  const pomdp::MacroStep ms = model.step_macro(s, tree_.action(a).action, rng_);
  // A child too small for its own histogram inherits its parent's entropy, except after a
  // position reading: readings pin the position to about obs_noise (under a step), so such a
  // history is localised (0) whatever its parent was.
  // A leaf value that reads the uncertainty gets the parent's as it now is (the entropy
  // heuristic keeps it so; the others would leave it at what the parent inherited).
  const double inherited = ms.last_reading.reading               ? 0.0
                           : h == 0                              ? root_entropy_
                           : context_.value->reads_uncertainty() ? node_entropy(h)
                                                                 : tree_.history(h).entropy;
  const int hao = tree_.child(a, ms.key, depth + 1, inherited);
  RefHistoryNode& child = tree_.history(hao);
  keep_particle(child.particles, child.particles_reached, ms.next, rng_);
  const RefTree::Pending pending = tree_.begin_update(a, hao, ms.reward);
  const double v = simulate(hao);
  return tree_.finish_update(h, a, hao, pending, v);
}

Plan RefSolver::plan(const pomdp::ParticleBelief& belief, const Budget& budget,
                     std::uint64_t seed) {
  const PlanClock clock;
  if (belief.size() == 0) throw std::invalid_argument("solver: the belief has no particles");
  if (budget.seconds <= 0 && budget.simulations <= 0)
    throw std::invalid_argument("solver: the budget needs seconds > 0 or simulations > 0");
  rng_ = Rng(seed);
  stats_ = {};
  belief_ = &belief;
  deadline_ = budget.deadline(clock);
  tree_.clear();
  const pomdp::Model& model = *context_.model;
  const bool entropy_needed = options_.leaf_entropy_weight > 0 ||
                              context_.value->reads_uncertainty() ||
                              (reference_ == Reference::Sbmp && context_.targets->uses_entropy());
  root_entropy_ =
      entropy_needed ? context_.uncertainty(model, belief.particles(), belief.weights()) : 0.0;
  tree_.add_history(0, root_entropy_);
  while (true) {
    if (budget.simulations > 0 && stats_.simulations >= budget.simulations) break;
    const double cpu = clock.cpu();
    if (budget.seconds > 0 && cpu >= budget.seconds) break;
    if (budget.capped(cpu)) {
      stats_.capped = true;
      break;
    }
    simulate(0);
    ++stats_.simulations;
  }
  Plan out;
  const auto& root = tree_.history(0);
  int best = -1;
  double best_w = -std::numeric_limits<double>::infinity();
  for (int a : root.actions) {
    const double w = tree_.log_policy_weight(a);
    if (best < 0 || w > best_w) best = a, best_w = w;
  }
  if (best >= 0) {
    out.action = tree_.action(best).action;
  } else {
    // No simulation finished inside the budget: act on the reference policy alone (its query
    // stopped at the deadline, already passed, unless the straight line is free).
    out.action = reference_ == Reference::Sbmp
                     ? sampler_->sample(belief.sample(rng_), root_entropy_, rng_, stats_, deadline_)
                     : random_primitive(model, rng_);
  }
  stats_.tree_nodes = std::int64_t(tree_.history_count() + tree_.action_count());
  stats_.root_actions = int(root.actions.size());
  stats_.root_value = root.V;
  stats_.total_seconds = clock.cpu();
  stats_.wall_seconds = clock.wall();
  out.stats = stats_;
  belief_ = nullptr;
  return out;
}

}  // namespace ropras3::planner::solvers
