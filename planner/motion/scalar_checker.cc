#include "planner/motion/scalar_checker.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "planner/motion/geometry.h"
#include "planner/motion/kernels.h"

namespace ropras3::planner::motion {

void validate_robot(const Robot& robot) {
  if (robot.shape == RobotShape::Box && !(robot.half.array() >= 0).all())
    throw std::invalid_argument(
        fmt::format("scene.robot.half = ({}, {}, {}): box half-extents must be >= 0",
                    robot.half.x(), robot.half.y(), robot.half.z()));
  if (robot.shape == RobotShape::Sphere && !(robot.radius >= 0))
    throw std::invalid_argument(
        fmt::format("scene.robot.radius = {}: a sphere radius must be >= 0", robot.radius));
  if (robot.count < 1)
    throw std::invalid_argument(
        fmt::format("scene.robot.count = {}: at least one robot is needed", robot.count));
  if (robot.dims != 2 && robot.dims != 3)
    throw std::invalid_argument(
        fmt::format("scene.robot.dims = {}: a robot moves in 2 or 3 dimensions", robot.dims));
}

void check_team_size(std::size_t size, int count) {
  if (size != std::size_t(3 * count))
    throw std::invalid_argument(
        fmt::format("team configuration of {} coordinates: scene.robot.count = {} needs {}", size,
                    count, 3 * count));
}

double config_distance(std::span<const double> a, std::span<const double> b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (b[i] - a[i]) * (b[i] - a[i]);
  return std::sqrt(s);
}

void throw_bad_segments(double length, double resolution, const char* who) {
  if (!(resolution > 0))
    throw std::invalid_argument(fmt::format("{}: resolution = {} must be > 0", who, resolution));
  throw std::invalid_argument(
      fmt::format("{}: a motion of length {} at resolution {} needs more than 2^30 samples", who,
                  length, resolution));
}

bool all_finite(std::span<const double> q) {
  for (double v : q)
    if (!std::isfinite(v)) return false;
  return true;
}

namespace {
Eigen::Vector3d lerp3(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t) {
  return {kernel::lerp(a.x(), b.x(), t), kernel::lerp(a.y(), b.y(), t),
          kernel::lerp(a.z(), b.z(), t)};
}
}  // namespace

ScalarChecker::ScalarChecker(const Scene& scene)
    : bounds_(scene.bounds),
      robot_(scene.robot),
      boxes_(scene.boxes),
      spheres_(scene.spheres),
      capsules_(scene.capsules),
      cylinders_(scene.cylinders) {
  validate_robot(robot_);
}

bool ScalarChecker::in_bounds(const Eigen::Vector3d& c) const {
  const Eigen::Vector3d ext =
      robot_.shape == RobotShape::Box ? robot_.half : Eigen::Vector3d::Constant(robot_.radius);
  const int n = robot_.dims == 2 ? 2 : 3;
  // A 2-D robot's z is not bounded, but a NaN or infinite one is no configuration (as for
  // SimdChecker, which rejects every non-finite coordinate).
  if (n == 2 && !std::isfinite(c.z())) return false;
  // Written as the comparisons that hold inside, so NaN coordinates are out (and infinite
  // ones fail a comparison).
  for (int i = 0; i < n; ++i)
    if (!(c[i] - ext[i] >= bounds_.lo[i]) || !(c[i] + ext[i] <= bounds_.hi[i])) return false;
  return true;
}

bool ScalarChecker::hits_obstacle(const Eigen::Vector3d& c) const {
  if (robot_.shape == RobotShape::Box) {
    const Eigen::Vector3d& h = robot_.half;
    for (const Box& b : boxes_)
      if (aabb_overlaps(c, h, b)) return true;
    for (const Sphere& s : spheres_)
      if (aabb_overlaps(c, h, s)) return true;
    for (const Capsule& cap : capsules_)
      if (aabb_overlaps(c, h, cap)) return true;
    for (const Cylinder& cyl : cylinders_)
      if (aabb_overlaps(c, h, cyl)) return true;
    return false;
  }
  const double r = robot_.radius;
  for (const Box& b : boxes_)
    if (sphere_overlaps(c, r, b)) return true;
  for (const Sphere& s : spheres_)
    if (sphere_overlaps(c, r, s)) return true;
  for (const Capsule& cap : capsules_)
    if (sphere_overlaps(c, r, cap)) return true;
  for (const Cylinder& cyl : cylinders_)
    if (sphere_overlaps(c, r, cyl)) return true;
  return false;
}

bool ScalarChecker::valid(const Eigen::Vector3d& c) const {
  return in_bounds(c) && !hits_obstacle(c);
}

bool ScalarChecker::robots_overlap(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  const Eigen::Vector3d t = a - b;
  if (robot_.shape == RobotShape::Box)
    return std::abs(t.x()) <= 2 * robot_.half.x() && std::abs(t.y()) <= 2 * robot_.half.y() &&
           std::abs(t.z()) <= 2 * robot_.half.z();
  const double d = 2 * robot_.radius;
  return t.x() * t.x() + t.y() * t.y() + t.z() * t.z() <= d * d;
}

bool ScalarChecker::valid_team(const std::vector<Eigen::Vector3d>& centres) const {
  if (int(centres.size()) != robot_.count)
    throw std::invalid_argument(fmt::format("valid_team: {} centres given, scene.robot.count = {}",
                                            centres.size(), robot_.count));
  for (const auto& c : centres)
    if (!valid(c)) return false;
  for (std::size_t i = 0; i < centres.size(); ++i)
    for (std::size_t j = i + 1; j < centres.size(); ++j)
      if (robots_overlap(centres[i], centres[j])) return false;
  return true;
}

bool ScalarChecker::valid_team(std::span<const double> q) const {
  check_team_size(q.size(), robot_.count);
  for (int r = 0; r < robot_.count; ++r)
    if (!valid({q[3 * r], q[3 * r + 1], q[3 * r + 2]})) return false;
  for (int r = 0; r < robot_.count; ++r)
    for (int s = r + 1; s < robot_.count; ++s)
      if (robots_overlap({q[3 * r], q[3 * r + 1], q[3 * r + 2]},
                         {q[3 * s], q[3 * s + 1], q[3 * s + 2]}))
        return false;
  return true;
}

bool ScalarChecker::team_motion_valid(std::span<const double> a, std::span<const double> b,
                                      double resolution) const {
  check_team_size(a.size(), robot_.count);
  check_team_size(b.size(), robot_.count);
  if (!(resolution > 0))
    throw std::invalid_argument(
        fmt::format("team_motion_valid: resolution = {} must be > 0", resolution));
  for (int r = 0; r < robot_.count; ++r)
    if (!in_bounds({a[3 * r], a[3 * r + 1], a[3 * r + 2]}) ||
        !in_bounds({b[3 * r], b[3 * r + 1], b[3 * r + 2]}))
      return false;
  const int n = motion_segments(config_distance(a, b), resolution, "team_motion_valid");
  if (!valid_team(a) || !valid_team(b)) return false;
  std::vector<double> q(a.size());
  for (int i = 1; i < n; ++i) {
    for (std::size_t c = 0; c < q.size(); ++c) q[c] = kernel::lerp(a[c], b[c], double(i) / n);
    if (!valid_team(q)) return false;
  }
  return true;
}

bool ScalarChecker::motion_valid(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                 double resolution) const {
  if (!(resolution > 0))
    throw std::invalid_argument(
        fmt::format("motion_valid: resolution = {} must be > 0", resolution));
  if (!in_bounds(a) || !in_bounds(b)) return false;
  const int n = motion_segments((b - a).norm(), resolution, "motion_valid");
  if (hits_obstacle(a) || hits_obstacle(b)) return false;
  for (int i = 1; i < n; ++i)
    if (!valid(lerp3(a, b, double(i) / n))) return false;
  return true;
}

}  // namespace ropras3::planner::motion
