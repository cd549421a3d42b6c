#include "planner/agent/free_space.h"

#include <algorithm>

namespace ropras3::planner::agent {

double step_check_resolution(const Scene& scene) {
  double width = 2 * scene.robot.radius;
  if (scene.robot.shape == RobotShape::Box) {
    width = 2 * scene.robot.half.x();
    for (int a = 1; a < scene.robot.dims; ++a) width = std::min(width, 2 * scene.robot.half[a]);
  }
  return std::min(0.5 * scene.params.step_size, std::max(width / 4, 1e-3));
}

pomdp::FreeSpace simd_free_space(std::shared_ptr<const motion::SimdChecker> checker,
                                 double resolution) {
  pomdp::FreeSpace f;
  f.valid = [checker](const Eigen::Vector3d& q) { return checker->valid(q); };
  f.step_valid = [checker, resolution](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return checker->motion_valid(a, b, resolution);
  };
  return f;
}

pomdp::FreeSpace simd_free_space(const Scene& scene) {
  return simd_free_space(std::make_shared<const motion::SimdChecker>(scene),
                         step_check_resolution(scene));
}

}  // namespace ropras3::planner::agent
