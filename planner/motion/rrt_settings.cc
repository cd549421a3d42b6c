#include "planner/motion/rrt_settings.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "planner/motion/simd_checker.h"
#include "planner/random.h"

namespace ropras3::planner::motion {

double free_space_scale(const Scene& scene, double resolution) {
  if (!(resolution > 0))
    throw std::invalid_argument(
        fmt::format("free_space_scale: resolution = {} must be > 0", resolution));
  const SimdChecker checker(scene);
  const Robot& r = scene.robot;
  const Eigen::Vector3d ext =
      r.shape == RobotShape::Box ? r.half : Eigen::Vector3d::Constant(r.radius);
  const int n = r.dims == 2 ? 2 : 3;
  const Eigen::Vector3d lo = scene.bounds.lo + ext, hi = scene.bounds.hi - ext;
  const double diagonal = (hi - lo).head(n).norm();
  Rng rng(0x5eed);  // fixed: one scene, one scale
  double total = 0;
  int rays = 0;
  for (int attempt = 0; attempt < 100 * kScaleRays && rays < kScaleRays; ++attempt) {
    Eigen::Vector3d a(r.fixed_z, r.fixed_z, r.fixed_z);
    for (int i = 0; i < n; ++i) a[i] = rng.uniform(lo[i], hi[i]);
    if (!checker.valid(a)) continue;
    Eigen::Vector3d u = Eigen::Vector3d::Zero();
    for (int i = 0; i < n; ++i) u[i] = rng.normal();
    if (!(u.norm() > 0)) continue;
    u.normalize();
    const Eigen::Vector3d b = a + diagonal * u;
    int segments = 0;
    const int free = checker.valid_prefix(a, b, resolution, &segments);
    total += diagonal * std::min(1.0, double(std::max(free - 1, 0)) / std::max(segments, 1));
    ++rays;
  }
  return rays > 0 ? total / rays : diagonal;
}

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
  if (s.resolution == 0) {
    const int n = dims == 2 ? 2 : 3;
    s.resolution = 0.5 * ext.head(n).minCoeff();
    if (scene.params.step_size > 0)
      s.resolution = std::min(s.resolution, 0.5 * scene.params.step_size);
    if (!(s.resolution > 0)) s.resolution = 0.05;
  }
  if (s.range == 0) {
    // A multiple of the free-space scale: long edges in open space, short ones in corridors
    // (OMPL's 0.2 x the box's diagonal is 14 m in a maze of 1-3 m passages). A team's edge
    // moves every robot, so its scale grows with the root of the team's size. kRangeScale was
    // measured with `ropras3 world reference` on the committed worlds (README, bench/README).
    const int per_robot = dims == 2 ? 2 : 3;
    s.range = kRangeScale * free_space_scale(scene, s.resolution) *
              std::sqrt(double(std::max(1, dims / per_robot)));
    if (!(s.range > 0)) s.range = 1;
  }
  if (s.max_iterations == 0) s.max_iterations = 20000;
  if (s.shortcut_attempts < 0) s.shortcut_attempts = 32;
  if (s.max_nodes == 0) s.max_nodes = int(std::min<long>(4L * s.max_iterations + 64, 100000));
  return s;
}

RrtSettings reference_settings(const Scene& scene) {
  RrtSettings s;
  s.max_seconds = 0;
  s.max_iterations = kReferenceIterations;
  const TaskParams& p = scene.params;
  s.max_iterations = int(p.extra_or("rrt_max_iterations", s.max_iterations, 1, 1e7, true));
  s.range = p.extra_or("rrt_range", s.range, 0, std::numeric_limits<double>::infinity());
  s.extend_to_collision = p.extra_or("rrt_extend", s.extend_to_collision ? 1 : 0, 0, 1, true) != 0;
  s.balance = p.extra_or("rrt_balance", s.balance ? 1 : 0, 0, 1, true) != 0;
  return s;
}

}  // namespace ropras3::planner::motion
