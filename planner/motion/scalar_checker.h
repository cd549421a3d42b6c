// ScalarChecker: the exact reference validity checks of scene.robot against a planner::Scene,
// one configuration at a time. The SIMD checker is tested against it, and the worlds tests
// compare it with MuJoCo's contacts.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <span>
#include <vector>

#include "planner/scene.h"

namespace ropras3::planner::motion {

// Throws std::invalid_argument naming the field when a robot's size, count or dims is unusable.
void validate_robot(const Robot& robot);
// Throws std::invalid_argument unless a team configuration has 3 coordinates per robot.
void check_team_size(std::size_t size, int count);
// Euclidean distance between two configurations of equal length.
double config_distance(std::span<const double> a, std::span<const double> b);
// motion_segments' error (out of line: it formats the message).
[[noreturn]] void throw_bad_segments(double length, double resolution, const char* who);
// The number of resolution steps of a motion of the given length: ceil(length / resolution).
// Throws std::invalid_argument naming `who` when resolution is not > 0, or when the motion would
// need more than 2^30 steps (a resolution far too fine for the scene). Both checkers call it
// only once the motion's ends are known finite and inside the bounds, so they sample alike.
inline int motion_segments(double length, double resolution, const char* who) {
  // Inline: every motion check asks it, and most checks take tens of nanoseconds.
  const double n = resolution > 0 ? std::ceil(length / resolution) : 0;
  if (!(resolution > 0) || !(n <= double(1 << 30))) [[unlikely]]
    throw_bad_segments(length, resolution, who);
  return int(n);
}
// Whether every coordinate is finite (NaN and infinite configurations are invalid).
bool all_finite(std::span<const double> q);

class ScalarChecker {
 public:
  // Copies what it needs of the scene (obstacles, bounds, robot); the scene may then go.
  // Throws std::invalid_argument naming the field when the robot's size or count is unusable.
  explicit ScalarChecker(const Scene& scene);

  // scene.robot (an axis-aligned box of half-extents robot.half, or a sphere of robot.radius)
  // centred at c: true when it lies inside scene.bounds (touching the bounds is allowed) and
  // overlaps no obstacle (touching an obstacle counts as a collision). A 2-D robot
  // (robot.dims == 2) is bounded in x and y only; callers pass c.z() = robot.fixed_z. A NaN or
  // infinite coordinate, z included, is invalid.
  bool valid(const Eigen::Vector3d& c) const;
  // A team of scene.robot.count robots of the same shape: each valid, and no two overlapping
  // (touching counts). Throws std::invalid_argument when the count does not match.
  bool valid_team(const std::vector<Eigen::Vector3d>& centres) const;
  // Straight motion a -> b: both ends and points at most `resolution` apart (ceil(|b - a| /
  // resolution) equal segments) are valid. Throws std::invalid_argument if resolution <= 0.
  bool motion_valid(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double resolution) const;

  // The same for a team configuration of 3 * robot.count coordinates (robot 0 first).
  bool valid_team(std::span<const double> q) const;
  // Straight team motion a -> b: the configurations a + (b - a) i / n, i = 0..n, n =
  // ceil(config_distance(a, b) / resolution), are valid teams (a and b used exactly).
  bool team_motion_valid(std::span<const double> a, std::span<const double> b,
                         double resolution) const;

  // The parts of valid(), for callers that need to know which failed.
  bool in_bounds(const Eigen::Vector3d& c) const;
  bool hits_obstacle(const Eigen::Vector3d& c) const;
  // Whether two robots of this shape centred at a and b overlap (touching counts).
  bool robots_overlap(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;

  const Robot& robot() const { return robot_; }
  const Bounds& bounds() const { return bounds_; }

 private:
  Bounds bounds_;
  Robot robot_;
  std::vector<Box> boxes_;
  std::vector<Sphere> spheres_;
  std::vector<Capsule> capsules_;
  std::vector<Cylinder> cylinders_;
};

}  // namespace ropras3::planner::motion
