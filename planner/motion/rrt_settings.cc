#include "planner/motion/rrt_settings.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ropras3::planner::motion {

RrtSettings resolve_settings(const RrtSettings& in, const Scene& scene, int dims) {
  RrtSettings s = in;
  auto bad = [](const char* field, double v, const char* why) {
    return std::invalid_argument(fmt::format("RrtSettings.{} = {}: {}", field, v, why));
  };
  if (s.range < 0) throw bad("range", s.range, "must be >= 0 (0 picks the default)");
  if (s.resolution < 0) throw bad("resolution", s.resolution, "must be >= 0 (0: default)");
  if (s.margin < 0) throw bad("margin", s.margin, "must be >= 0");
  if (s.max_iterations < 0) throw bad("max_iterations", s.max_iterations, "must be >= 0");
  if (s.max_nodes < 0) throw bad("max_nodes", s.max_nodes, "must be >= 0");
  if (!(s.goal_bias >= 0 && s.goal_bias <= 1)) throw bad("goal_bias", s.goal_bias, "not in [0, 1]");

  const Robot& r = scene.robot;
  const Eigen::Vector3d ext =
      r.shape == RobotShape::Box ? r.half : Eigen::Vector3d::Constant(r.radius);
  if (s.range == 0) {
    // The diagonal of the box robot centres can occupy, over all configuration coordinates.
    const int per_robot = dims == 2 ? 2 : 3;
    const int robots = dims / per_robot;
    double sq = 0;
    for (int i = 0; i < per_robot; ++i) {
      const double w = std::max(0.0, scene.bounds.hi[i] - scene.bounds.lo[i] - 2 * ext[i]);
      sq += robots * w * w;
    }
    s.range = 0.2 * std::sqrt(sq);
    if (!(s.range > 0)) s.range = 1;
  }
  if (s.resolution == 0) {
    const int n = dims == 2 ? 2 : 3;
    s.resolution = 0.5 * ext.head(n).minCoeff();
    if (scene.params.step_size > 0)
      s.resolution = std::min(s.resolution, 0.5 * scene.params.step_size);
    if (!(s.resolution > 0)) s.resolution = 0.05;
  }
  if (s.max_iterations == 0) s.max_iterations = 20000;
  if (s.shortcut_attempts < 0) s.shortcut_attempts = 32;
  if (s.max_nodes == 0) s.max_nodes = int(std::min<long>(4L * s.max_iterations + 64, 100000));
  return s;
}

}  // namespace ropras3::planner::motion
