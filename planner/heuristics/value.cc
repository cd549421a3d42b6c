#include "planner/heuristics/value.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "planner/pomdp/rules.h"
#include "planner/scenarios/dronetag_model.h"
#include "planner/scenarios/lightdark_model.h"

namespace ropras3::planner::heuristics {
namespace {

// sum_{k<n} gamma^k
double geometric(double gamma, double n) {
  return gamma == 1.0 ? n : (1 - std::pow(gamma, n)) / (1 - gamma);
}

}  // namespace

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
    const Eigen::Vector3d p = model_.robot_position(s, 0);
    double best = std::numeric_limits<double>::infinity();
    std::array<Move, kMaxMoves> ties{};
    int nties = 0;
    for (int m = 0; m < nm; ++m) {
      const double d = moves_(p + move_delta(Move(m), step));
      if (d < best) {
        best = d;
        nties = 0;
      }
      if (d == best) ties[nties++] = Move(m);
    }
    const Move mv = nties > 0 ? ties[rng.below(std::uint64_t(nties))] : Move(rng.below(nm));
    const pomdp::Step st = model_.step(s, std::span<const Move>(&mv, 1), rng);
    total += gk * st.reward;
    gk *= model_.discount();
    s = st.next;
  }
  if (!s.terminal) total += gk * tail_->value(s, rng);
  return total;
}

CaptureValue::CaptureValue(const pomdp::Model& model) : model_(model) {}

double CaptureValue::value(const pomdp::State& s, Rng&) const {
  if (s.terminal) return 0;
  const auto& dt = static_cast<const scenarios::DroneTagModel&>(model_);
  const auto& r = dt.rules();
  const Eigen::Vector3d target = dt.target_position(s);
  double dmin = std::numeric_limits<double>::infinity();
  for (int i = 0; i < dt.robots(); ++i)
    dmin = std::min(dmin, (dt.robot_position(s, i) - target).norm());
  const double k = std::ceil(std::max(0.0, dmin - r.capture_radius) / r.step);
  const int remaining = std::max(0, model_.params().max_steps - s.t);
  const double g = model_.discount();
  const double steps = model_.params().step_reward;
  if (k > remaining) return steps * geometric(g, remaining);
  return steps * geometric(g, std::max(k, 1.0)) +
         std::pow(g, std::max(k - 1, 0.0)) * r.capture_reward;
}

MovesToGoal lightdark_moves_to_goal(const pomdp::Model& model) {
  const auto& ld = static_cast<const scenarios::LightDarkModel&>(model);
  const Eigen::Vector2d goal = ld.episode().goal;
  const double step = model.params().step_size;
  const double radius = pomdp::rules::LightDarkRules::from_params(model.params()).goal_radius;
  return [goal, step, radius](const Eigen::Vector3d& p) {
    const double manhattan = std::abs(p.x() - goal.x()) + std::abs(p.y() - goal.y());
    // Within the radius the goal is reached; the last move only has to cross its edge.
    return std::ceil(std::max(0.0, manhattan - radius) / step);
  };
}

}  // namespace ropras3::planner::heuristics
