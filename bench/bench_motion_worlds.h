// bench_motion's problems, from the committed worlds (benchmarks build no scenes in code): a
// world's scene with seeded start and goal configurations, valid and far apart.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "planner/motion/scalar_checker.h"
#include "planner/random.h"
#include "sim/world/world.h"

namespace ropras3::bench {

struct Problem {
  planner::Scene scene;
  std::vector<double> start, goal;  // configurations of the scene's planner dimension
};

// `count` problems in worlds/NAME.xml, the k-th from seed k + 1: every robot's start and goal
// drawn uniformly over the free space of the map (a 2-D robot at its height), redrawn until
// both team configurations are valid and each robot's goal is at least half the map's
// smaller side from its start.
inline std::vector<Problem> world_problems(const std::string& name, int count) {
  const sim::world::World world =
      sim::world::World::load(std::string(ROPRAS3_SOURCE_DIR) + "/worlds/" + name + ".xml");
  const planner::Scene& s = world.scene();
  const planner::Robot& robot = s.robot;
  const planner::motion::ScalarChecker checker(s);
  const Eigen::Vector3d ext = robot.shape == planner::RobotShape::Box
                                  ? robot.half
                                  : Eigen::Vector3d::Constant(robot.radius);
  const Eigen::Vector3d lo = s.bounds.lo + ext, hi = s.bounds.hi - ext;
  const double far = 0.5 * std::min(hi.x() - lo.x(), hi.y() - lo.y());
  std::vector<Problem> out;
  for (int k = 0; k < count; ++k) {
    planner::Rng rng(std::uint64_t(k + 1));
    auto draw = [&] {
      std::vector<Eigen::Vector3d> team;
      for (int r = 0; r < robot.count; ++r) {
        Eigen::Vector3d p(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()),
                          rng.uniform(lo.z(), hi.z()));
        if (robot.dims == 2) p.z() = robot.fixed_z;
        team.push_back(p);
      }
      return team;
    };
    auto config = [&](const std::vector<Eigen::Vector3d>& team) {
      std::vector<double> q;
      for (const Eigen::Vector3d& p : team)
        for (int a = 0; a < robot.dims; ++a) q.push_back(p[a]);
      return q;
    };
    for (;;) {
      const std::vector<Eigen::Vector3d> start = draw(), goal = draw();
      bool apart = true;
      for (int r = 0; r < robot.count; ++r)
        apart = apart && (goal[r] - start[r]).head<2>().norm() >= far;
      if (!apart || !checker.valid_team(start) || !checker.valid_team(goal)) continue;
      out.push_back({s, config(start), config(goal)});
      break;
    }
  }
  return out;
}

}  // namespace ropras3::bench
