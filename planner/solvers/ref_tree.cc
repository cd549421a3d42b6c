#include "planner/solvers/ref_tree.h"

#include <algorithm>
#include <cmath>

namespace ropras3::planner::solvers {

void RefActionNode::reset() {
  action.robots = 1;
  empty_keeping_small(action.moves, kKeepMoves);
  discount_k = 1;
  n = 0;
  R = D = 0;
  ref_weight = 0;
  prior_q = prior_n = 0;
  empty_keeping_small(children, kKeepEdges);
}

void RefHistoryNode::reset() {
  depth = 0;
  n = 0;
  log_w = -std::numeric_limits<double>::infinity();
  V = 0;
  empty_keeping_small(actions, kKeepEdges);
  empty_keeping_small(particles, kKeepParticles);
  particles_reached = 0;
  entropy = 0;
  entropy_particles = 0;
  leaf_visits = 0;
}

void RefTree::clear() {
  histories_.clear();
  actions_.clear();
}

int RefTree::add_history(int depth, double entropy) {
  RefHistoryNode& h = histories_.push();
  h.depth = depth;
  h.entropy = entropy;
  return int(histories_.size()) - 1;
}

int RefTree::add_action(int h, MacroAction a, double discount_k) {
  RefActionNode& n = actions_.push();
  n.action = std::move(a);
  n.discount_k = discount_k;
  const int id = int(actions_.size()) - 1;
  history(h).actions.push_back(id);
  return id;
}

int RefTree::find_action(int h, const MacroAction& a) const {
  for (int id : history(h).actions)
    if (action(id).action == a) return id;
  return -1;
}

int RefTree::child(int a, pomdp::ObsKey k, int depth, double entropy) {
  for (const auto& [key, id] : action(a).children)
    if (key == k) return id;
  const int id = add_history(depth, entropy);
  action(a).children.emplace_back(k, id);
  return id;
}

RefTree::Pending RefTree::begin_update(int a, int hao, double r) {
  Pending p{history(hao).n, history(hao).V};
  RefActionNode& an = action(a);
  an.n += 1;
  an.R += (r - an.R) / double(an.n);
  return p;
}

double RefTree::finish_update(int h, int a, int hao, const Pending& p, double v_hao) {
  RefActionNode& an = action(a);
  // D(ha) = sum_o N(hao) V(hao) / N(ha): remove hao's old share, add its new one.
  const double n_hao = double(history(hao).n);
  an.D = (double(an.n - 1) * an.D - double(p.n_old) * p.v_old + n_hao * v_hao) / double(an.n);
  RefHistoryNode& hn = history(h);
  hn.n += 1;
  if (mean_backup_) {
    hn.V = mean_from_children(h);
    const double w =
        mean_backup_visits_ > 0 ? std::min(1.0, double(hn.n) / mean_backup_visits_) : 1.0;
    if (w < 1) hn.V = w * hn.V + (1 - w) * log_w_from_children(h) / node_eta(h);
    hn.log_w = eta_ * hn.V;
  } else {
    hn.log_w = log_w_from_children(h);
    hn.V = hn.log_w / node_eta(h);
  }
  return hn.V;
}

double RefTree::mean_from_children(int h) const {
  const RefHistoryNode& hn = history(h);
  double sum = 0;
  for (int a : hn.actions)
    if (action(a).n > 0) sum += double(action(a).n) * q(a);
  return sum / double(std::max<std::int64_t>(hn.n - hn.leaf_visits, 1));
}

double RefTree::record_leaf(int h, double v) {
  RefHistoryNode& hn = history(h);
  hn.n += 1;
  hn.V += (v - hn.V) / double(hn.n);
  hn.log_w = eta_ * hn.V;
  return hn.V;
}

double RefTree::record_new_leaf(int h, double v) {
  history(h).leaf_visits += 1;
  return record_leaf(h, v);
}

double RefTree::log_weight_at(int a, double eta) const {
  const RefActionNode& an = action(a);
  if (an.n == 0) return -std::numeric_limits<double>::infinity();
  return std::log(double(an.n)) + eta * q(a);
}

double RefTree::log_policy_weight(int a) const {
  return log_weight_at(a, eta_);
}

double RefTree::node_eta(int h) const {
  if (!(soft_backup_visits_ > 0)) return eta_;
  const double share = double(std::max<std::int64_t>(history(h).n, 1)) / soft_backup_visits_;
  return eta_ * std::min(1.0, share);
}

double RefTree::log_w_from_children(int h) const {
  const RefHistoryNode& hn = history(h);
  const double eta_h = node_eta(h);
  auto log_weight = [&](int a) { return log_weight_at(a, eta_h); };
  double m = -std::numeric_limits<double>::infinity();
  for (int a : hn.actions) m = std::max(m, log_weight(a));
  if (!std::isfinite(m) || hn.n == 0) return -std::numeric_limits<double>::infinity();
  double s = 0;
  for (int a : hn.actions)
    if (action(a).n > 0) s += std::exp(log_weight(a) - m);
  return m + std::log(s) - std::log(double(std::max<std::int64_t>(hn.n - hn.leaf_visits, 1)));
}

}  // namespace ropras3::planner::solvers
