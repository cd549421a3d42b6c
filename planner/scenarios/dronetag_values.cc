#include "planner/scenarios/dronetag_values.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>

#include "planner/scenarios/dronetag_model.h"
#include "planner/scenarios/dronetag_rules.h"

namespace ropras3::planner::scenarios {

using heuristics::geometric;

CaptureValue::CaptureValue(const pomdp::Model& model) : model_(model) {}

double CaptureValue::value(const pomdp::State& s, Rng&) const {
  if (s.terminal) return 0;
  const auto& dt = static_cast<const DroneTagModel&>(model_);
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

PursuitValue::PursuitValue(const pomdp::Model& model, int lookahead)
    : model_(model), lookahead_(lookahead) {}

double PursuitValue::steps_to_capture(const pomdp::State& s) const {
  const auto& dt = static_cast<const DroneTagModel&>(model_);
  const auto& r = dt.rules();
  const int n = dt.robots();
  const Eigen::Vector3d target = dt.target_position(s);
  std::array<Eigen::Vector3d, 4> drones;
  for (int i = 0; i < n; ++i) drones[i] = dt.robot_position(s, i);
  const auto [chaser, dist] =
      rules::closest_drone(std::span<const Eigen::Vector3d>(drones.data(), n), target);
  if (dist <= r.capture_radius) return 0;
  // Phase 1: the nearest drone closes to the flee radius.
  const double approach = std::ceil(std::max(0.0, dist - r.flee_radius) / r.step);
  const Eigen::Vector3d away = (target - drones[chaser]) / dist;
  // Phase 2: the flight; the first step some drone can meet it (cardinal moves, L1).
  for (int t = 0; t <= lookahead_; ++t) {
    const Eigen::Vector3d p = rules::flight_point(r, target, away, t);
    const double time = approach + t;
    for (int i = 0; i < n; ++i) {
      const double moves =
          std::ceil(std::max(0.0, (p - drones[i]).lpNorm<1>() - r.capture_radius) / r.step);
      if (moves <= time) return std::max(time, 1.0);
    }
  }
  return std::numeric_limits<double>::infinity();
}

double PursuitValue::value(const pomdp::State& s, Rng&) const {
  if (s.terminal) return 0;
  const auto& r = static_cast<const DroneTagModel&>(model_).rules();
  const double k = steps_to_capture(s);
  const int remaining = std::max(0, model_.params().max_steps - s.t);
  const double g = model_.discount();
  const double step_reward = model_.params().step_reward;
  if (!(k <= remaining)) return step_reward * geometric(g, remaining);
  return step_reward * geometric(g, std::max(k, 1.0)) +
         std::pow(g, std::max(k - 1, 0.0)) * r.capture_reward;
}

}  // namespace ropras3::planner::scenarios
