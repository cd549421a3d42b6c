#include "planner/scenarios/dronetag_rules.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace ropras3::planner::scenarios::rules {

DroneTagRules DroneTagRules::from_scene(const Scene& scene) {
  DroneTagRules r;
  // The target shares the drones' state space (the paper's S, [0, 30]^2 x [0, 4] for every
  // body): the box a drone's centre can occupy, the world's `bounds` (the box a drone's body
  // stays in) less the drone's half-extents. Wrapping at the body box left a strip along each
  // side that the target could enter but, fleeing outwards, not leave: a step that stayed in
  // the strip put it closer to the wall than the free-space check allows, so it stood still
  // (for 330 moves in two Drone Tag episodes at 1 s).
  const Eigen::Vector3d margin = scene.robot.shape == RobotShape::Box
                                     ? scene.robot.half
                                     : Eigen::Vector3d::Constant(scene.robot.radius);
  r.bounds.lo = scene.bounds.lo + margin;
  r.bounds.hi = scene.bounds.hi - margin;
  r.step = scene.params.step_size;
  r.reading_sd = scene.params.obs_noise;
  r.capture_reward = scene.params.goal_reward;
  const double inf = std::numeric_limits<double>::infinity();
  r.flee_radius = scene.params.extra_or("flee_radius", r.flee_radius, 0, inf);
  r.sense_radius = scene.params.extra_or("sense_radius", r.sense_radius, 0, inf);
  r.capture_radius = scene.params.extra_or("capture_radius", r.capture_radius, 0, inf);
  return r;
}

std::pair<int, double> closest_drone(std::span<const Eigen::Vector3d> drones,
                                     const Eigen::Vector3d& target) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < drones.size(); ++i) {
    const double d = (drones[i] - target).norm();
    if (d < best_d) {
      best_d = d;
      best = int(i);
    }
  }
  return {best, best_d};
}

Eigen::Vector3d target_step(const DroneTagRules& rules, const Eigen::Vector3d& target,
                            std::span<const Eigen::Vector3d> drones, Rng& rng,
                            const std::function<bool(const Eigen::Vector3d&)>& free) {
  Eigen::Vector3d next = target;
  const auto [closest, dist] = closest_drone(drones, target);
  if (closest >= 0 && dist <= rules.flee_radius && dist > 0) {
    next += rules.step * (target - drones[closest]) / dist;
  } else {
    next += move_delta(Move(rng.below(kMaxMoves)), rules.step);
  }
  next = teleport(rules, next);
  if (free && !free(next)) return target;
  return next;
}

Eigen::Vector3d teleport(const DroneTagRules& rules, Eigen::Vector3d p) {
  for (int a = 0; a < 2; ++a) {
    const double lo = rules.bounds.lo[a], hi = rules.bounds.hi[a], span = hi - lo;
    if (p[a] > hi) p[a] = lo + std::fmod(p[a] - hi, span);
    if (p[a] < lo) p[a] = hi - std::fmod(lo - p[a], span);
  }
  p.z() = std::clamp(p.z(), rules.bounds.lo.z(), rules.bounds.hi.z());
  return p;
}

Eigen::Vector3d flight_point(const DroneTagRules& rules, const Eigen::Vector3d& target,
                             const Eigen::Vector3d& away, int t) {
  return teleport(rules, target + (rules.step * t) * away);
}

bool flight_wrapped(const DroneTagRules& rules, const Eigen::Vector3d& target,
                    const Eigen::Vector3d& away, int t) {
  const Eigen::Vector3d raw = target + (rules.step * t) * away;
  for (int a = 0; a < 2; ++a)
    if (raw[a] > rules.bounds.hi[a] || raw[a] < rules.bounds.lo[a]) return true;
  return false;
}

bool target_captured(const DroneTagRules& rules, std::span<const Eigen::Vector3d> drones,
                     const Eigen::Vector3d& target) {
  return closest_drone(drones, target).second <= rules.capture_radius;
}

bool target_sensed(const DroneTagRules& rules, std::span<const Eigen::Vector3d> drones,
                   const Eigen::Vector3d& target) {
  return closest_drone(drones, target).second <= rules.sense_radius;
}

}  // namespace ropras3::planner::scenarios::rules
