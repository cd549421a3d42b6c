// Multi-Drone Tag's rules (../shared/SCENARIOS.md): the target's flight, sensing and capture.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <span>
#include <utility>

#include "planner/random.h"
#include "planner/scenarios/rules.h"
#include "planner/scene.h"

namespace ropras3::planner::scenarios::rules {

struct DroneTagRules {
  Bounds bounds;
  double step = 0.5;            // drones and target
  double flee_radius = 4.0;     // the target flees when a drone is this close
  double sense_radius = 5.0;    // a drone reads the target's position within this
  double capture_radius = 1.5;  // capture when a drone is this close
  double reading_sd = 0.5;      // std. dev. of the shared target reading, per axis
  double capture_reward = 500;
  // From scene.bounds and params (step_size, obs_noise, goal_reward) and the extra entries
  // flee_radius, sense_radius, capture_radius when present.
  static DroneTagRules from_scene(const Scene& scene);
};

// Index of the drone closest to the target, and its distance.
std::pair<int, double> closest_drone(std::span<const Eigen::Vector3d> drones,
                                     const Eigen::Vector3d& target);
// The target's next position. If a drone is within flee_radius it moves `step` straight
// away from the closest one; otherwise one of the six cardinal moves at random. Leaving the
// box in x or y teleports it to the opposite side (it wraps around); z is clamped (the floor
// and ceiling are not "sides"). `free` (may be empty) rejects positions inside obstacles: the
// target then stays where it was.
Eigen::Vector3d target_step(const DroneTagRules& rules, const Eigen::Vector3d& target,
                            std::span<const Eigen::Vector3d> drones, Rng& rng,
                            const std::function<bool(const Eigen::Vector3d&)>& free = {});
// Where the target is after moving to p: leaving the box in x or y teleports it to the
// opposite side (it wraps around), z is clamped. The part of target_step after the move.
Eigen::Vector3d teleport(const DroneTagRules& rules, Eigen::Vector3d p);
// Where a target at `target` is after t steps of straight flight along unit `away` (its rule
// while the nearest drone chases it): teleport(target + t * step * away). The wrap is modular, so
// this is the same as t single steps.
Eigen::Vector3d flight_point(const DroneTagRules& rules, const Eigen::Vector3d& target,
                             const Eigen::Vector3d& away, int t);
// Whether that flight has crossed the boundary in x or y by step t (it came back in elsewhere).
bool flight_wrapped(const DroneTagRules& rules, const Eigen::Vector3d& target,
                    const Eigen::Vector3d& away, int t);
bool target_captured(const DroneTagRules& rules, std::span<const Eigen::Vector3d> drones,
                     const Eigen::Vector3d& target);
bool target_sensed(const DroneTagRules& rules, std::span<const Eigen::Vector3d> drones,
                   const Eigen::Vector3d& target);

}  // namespace ropras3::planner::scenarios::rules
