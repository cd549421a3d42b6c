#include "planner/heuristics/value.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace ropras3::planner::heuristics {
namespace {

// The move from p that most shortens the moves to the goal, ties broken at random (a random
// move where every neighbour is unreachable): the rollouts' policy.
Move downhill(const MovesToGoal& moves, const Eigen::Vector3d& p, double step, int nm, Rng& rng) {
  double best = std::numeric_limits<double>::infinity();
  std::array<Move, kMaxMoves> ties{};
  int nties = 0;
  for (int m = 0; m < nm; ++m) {
    const double d = moves(p + move_delta(Move(m), step));
    if (d < best) {
      best = d;
      nties = 0;
    }
    if (d == best) ties[nties++] = Move(m);
  }
  return nties > 0 ? ties[rng.below(std::uint64_t(nties))] : Move(rng.below(nm));
}

}  // namespace

double geometric(double gamma, double n) {
  return gamma == 1.0 ? n : (1 - std::pow(gamma, n)) / (1 - gamma);
}

GoalDistanceValue::GoalDistanceValue(const pomdp::Model& model, MovesToGoal moves,
                                     double horizon_reward)
    : model_(model), moves_(std::move(moves)), horizon_reward_(horizon_reward) {}

double GoalDistanceValue::value_at(double d, int remaining) const {
  const auto& p = model_.params();
  const double g = model_.discount();
  remaining = std::max(remaining, 0);
  if (!std::isfinite(d) || d > remaining)
    return p.step_reward * geometric(g, remaining) + std::pow(g, remaining) * horizon_reward_;
  // d moves, the last of which collects the goal reward (a non-terminal state always needs
  // at least one: its lattice node may lie in the goal while it does not).
  d = std::max(d, 1.0);
  return p.step_reward * geometric(g, d) + std::pow(g, d - 1) * p.goal_reward;
}

double GoalDistanceValue::value(const pomdp::State& s, Rng&) const {
  if (s.terminal) return 0;
  return value_at(moves_(model_.robot_position(s, 0)), model_.params().max_steps - s.t);
}

RolloutValue::RolloutValue(const pomdp::Model& model, MovesToGoal moves,
                           std::shared_ptr<const ValueHeuristic> tail, int steps)
    : model_(model), moves_(std::move(moves)), tail_(std::move(tail)), steps_(steps) {}

double RolloutValue::value(const pomdp::State& s0, Rng& rng) const {
  pomdp::State s = s0;
  double total = 0, gk = 1;
  const double step = model_.params().step_size;
  const int nm = model_.moves_per_robot();
  for (int k = 0; k < steps_ && !s.terminal; ++k) {
    const Move mv = downhill(moves_, model_.robot_position(s, 0), step, nm, rng);
    const pomdp::Step st = model_.step(s, std::span<const Move>(&mv, 1), rng);
    total += gk * st.reward;
    gk *= model_.discount();
    s = st.next;
  }
  if (!s.terminal) total += gk * tail_->value(s, rng);
  return total;
}

BeliefRolloutValue::BeliefRolloutValue(const pomdp::Model& model, MovesToGoal moves,
                                       std::shared_ptr<const ValueHeuristic> tail, int steps)
    : model_(model), moves_(std::move(moves)), tail_(std::move(tail)), steps_(steps) {}

bool BeliefRolloutValue::inside(const Eigen::Vector3d& p) const {
  const auto& b = model_.scene().bounds;
  for (int a = 0; a < model_.robot_dims(); ++a)
    if (!(p[a] >= b.lo[a] && p[a] <= b.hi[a])) return false;
  return true;
}

double BeliefRolloutValue::value(const pomdp::State& s, Rng& rng) const {
  return value(s, std::span<const pomdp::State>(&s, 1), rng);
}

double BeliefRolloutValue::value(const pomdp::State& s0, std::span<const pomdp::State> history,
                                 Rng& rng) const {
  pomdp::State s = s0;
  Eigen::Vector3d anchor = model_.robot_position(
      history.empty() ? s0 : history[std::size_t(rng.below(history.size()))], 0);
  double total = 0, gk = 1;
  const double step = model_.params().step_size;
  const int nm = model_.moves_per_robot();
  for (int k = 0; k < steps_ && !s.terminal; ++k) {
    const Move mv = downhill(moves_, anchor, step, nm, rng);
    // The anchor takes the move when it leads to a cell the field reaches (a wall or a danger
    // zone does not) inside the bounds (the field clamps points outside to its edge), else
    // stays, as a blocked robot does.
    const Eigen::Vector3d to = anchor + move_delta(mv, step);
    if (std::isfinite(moves_(to)) && inside(to)) anchor = to;
    const pomdp::Step st = model_.step(s, std::span<const Move>(&mv, 1), rng);
    total += gk * st.reward;
    gk *= model_.discount();
    s = st.next;
    if (st.obs.reading) anchor = model_.robot_position(s, 0);
  }
  if (!s.terminal) total += gk * tail_->value(s, rng);
  return total;
}

LandmarkDetourValue::LandmarkDetourValue(std::shared_ptr<const GoalDistanceValue> goal,
                                         MovesToGoal via_landmark)
    : goal_(std::move(goal)), via_(std::move(via_landmark)) {}

double LandmarkDetourValue::value(const pomdp::State& s, Rng& rng) const {
  return goal_->value(s, rng);
}

double LandmarkDetourValue::value(const pomdp::State& s, std::span<const pomdp::State>,
                                  double uncertainty, Rng& rng) const {
  const double direct = goal_->value(s, rng);
  const double u = std::clamp(uncertainty, 0.0, 1.0);
  if (s.terminal || u <= 0) return direct;
  const Eigen::Vector3d p = goal_->model().robot_position(s, 0);
  const double via = via_(p);
  if (!std::isfinite(via)) return direct;
  const int remaining = goal_->model().params().max_steps - s.t;
  return (1 - u) * direct + u * goal_->value_at(via, remaining);
}

}  // namespace ropras3::planner::heuristics
