#include "sim/world/task_checks.h"

#include <fmt/format.h>

#include <cmath>

#include "planner/scenarios/dronetag_model.h"
#include "sim/world/world_error.h"

namespace ropras3::sim::world {

void check_step_size(const std::string& path, const planner::Scene& scene) {
  const double step = scene.params.step_size;
  const int axes = scene.robot.dims == 2 ? 2 : 3;
  const Eigen::Vector3d extent = scene.bounds.hi - scene.bounds.lo;
  double longest = 0, points = 1;
  for (int a = 0; a < axes; ++a) {
    longest = std::max(longest, extent[a]);
    points *= std::floor(std::max(0.0, extent[a]) / step) + 1;
  }
  const std::string element = fmt::format("{}: custom numeric 'step_size'", path);
  const std::string span =
      axes == 2 ? fmt::format("{:g} x {:g} m", extent.x(), extent.y())
                : fmt::format("{:g} x {:g} x {:g} m", extent.x(), extent.y(), extent.z());
  if (step > longest)
    throw WorldError(
        fmt::format("{}: {:g} is larger than the world (its bounds span {}): no move stays inside",
                    element, step, span));
  if (points > kMaxLatticePoints)
    throw WorldError(
        fmt::format("{}: {:g} is too small for the world (its bounds span {}): the "
                    "move lattice would have {:.3g} points (at most {:g})",
                    element, step, span, points, kMaxLatticePoints));
}

namespace {

// Whether two of the robot's hulls, centred at a and b, overlap or touch (the planner's checks
// count touching as a collision).
bool hulls_meet(const planner::Robot& robot, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = (a - b).cwiseAbs();
  if (robot.shape == planner::RobotShape::Sphere) return d.norm() <= 2 * robot.radius;
  return (d.array() <= 2 * robot.half.array()).all();
}

std::string hull_text(const planner::Robot& robot) {
  if (robot.shape == planner::RobotShape::Sphere)
    return fmt::format("a sphere of radius {:g} m", robot.radius);
  return fmt::format("a box of {:g} x {:g} x {:g} m", 2 * robot.half.x(), 2 * robot.half.y(),
                     2 * robot.half.z());
}

}  // namespace

void check_drone_starts(const std::string& path, const planner::Scene& scene) {
  if (scene.robot.count < 2) return;
  const auto starts = planner::scenarios::drone_starts(scene);
  for (std::size_t i = 0; i < starts.size(); ++i)
    for (std::size_t j = i + 1; j < starts.size(); ++j) {
      if (!hulls_meet(scene.robot, starts[i].at, starts[j].at)) continue;
      const std::string where =
          starts[i].spawn.empty()
              ? fmt::format("bodies 'drone{}' and 'drone{}'", i, j)
              : fmt::format("sites '{}' and '{}'", starts[i].spawn, starts[j].spawn);
      const std::string how =
          starts[i].spawn.empty()
              ? "at the default starts (a square of side 1.5 m around the map's centre; add "
                "spawn sites, one per drone, to place them)"
              : fmt::format("where drone{} and drone{} start", i, j);
      throw WorldError(fmt::format(
          "{}: {}: the drones' hulls ({} each) overlap {}: centres {:.3g} m apart", path, where,
          hull_text(scene.robot), how, (starts[i].at - starts[j].at).norm()));
    }
}

}  // namespace ropras3::sim::world
