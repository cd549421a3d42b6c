// planner::Scene: what the planner knows of a world, as plain data (no MuJoCo).
//
// sim::extract_scene fills it from an MJCF file; the motion core builds its collision
// structures from it and the POMDP models read their regions and parameters from it.
// All coordinates are world coordinates in metres. 2-D worlds (Light-Dark, Maze2D) are
// still described in 3-D: the robot moves in x, y at a fixed height `robot.fixed_z`.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace ropras3::planner {

// A box of half-extents `half` centred at `center`, rotated by `rot` (world-from-box).
// Axis-aligned boxes have rot = identity; `axis_aligned` says so, so checks can skip it.
struct Box {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
  bool axis_aligned = true;
  std::string name;  // the MuJoCo geom's name (or "geom<id>"), for messages only
};

struct Sphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0;
  std::string name;
};

// The set of points within `radius` of the segment p0–p1.
struct Capsule {
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero();
  double radius = 0;
  std::string name;
};

// A solid cylinder: points within `radius` of the axis through `center` along unit `axis`,
// and within `half_length` of `center` along it.
struct Cylinder {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double half_length = 0;
  double radius = 0;
  std::string name;
};

// The map's box: every configuration of every robot stays inside it.
struct Bounds {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  Eigen::Vector3d hi = Eigen::Vector3d::Zero();
};

enum class RegionKind { Landmark, Danger, Goal, Spawn, Light };
enum class RegionShape { Box, Sphere, Cylinder };

// A semantic region (a MuJoCo site found by name prefix). For a Box `half` is its
// half-extents; for a Sphere half.x() is the radius; for a Cylinder (axis along the site's
// local z) half.x() is the radius and half.z() the half-length.
struct Region {
  RegionKind kind = RegionKind::Landmark;
  RegionShape shape = RegionShape::Box;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
  std::string name;

  // Whether the point is inside (boundary included). In 2-D worlds pass p with the
  // region's own z to test in the plane (see Scene::contains2d).
  bool contains(const Eigen::Vector3d& p) const;
};

// The robot's collision shape, as the planner sees it.
enum class RobotShape { Box, Sphere };
struct Robot {
  RobotShape shape = RobotShape::Box;
  Eigen::Vector3d half = Eigen::Vector3d::Constant(0.25);  // Box half-extents
  double radius = 0.25;                                    // Sphere radius
  int count = 1;         // 1, or 4 for the drone team (drones also avoid each other)
  int dims = 2;          // configuration dimension per robot: 2 (x, y) or 3 (x, y, z)
  double fixed_z = 0.5;  // the height of a 2-D robot's centre
};

// Task parameters from the world file's <custom><numeric/text> entries. Defaults are the
// values of ../shared/SCENARIOS.md; each is documented in worlds/README.md.
struct TaskParams {
  std::string scenario;         // the world's (planner/scenarios/); every world says
  double step_size = 1.0;       // length of one primitive move
  double slip_prob = 0.2;       // probability a move goes orthogonal to the intended one
  double obs_noise = 0.1;       // std. dev. of a position reading
  double step_reward = -0.1;    // reward of every primitive step
  double goal_reward = 800;     // terminal reward on reaching a goal
  double danger_reward = -800;  // terminal reward on entering a danger zone
  int max_steps = 800;          // horizon in primitive steps
  double discount = 0.99;
  std::map<std::string, double> extra;  // scenario-specific entries, by name

  // extra[name] if present, else fallback. A present value outside [lo, hi] (or, with
  // whole = true, not a whole number) throws std::invalid_argument naming the entry, so every
  // optional world entry is checked by one rule wherever it is read.
  double extra_or(const std::string& name, double fallback, double lo, double hi,
                  bool whole = false) const;
};

struct Scene {
  Bounds bounds;
  std::vector<Box> boxes;
  std::vector<Sphere> spheres;
  std::vector<Capsule> capsules;
  std::vector<Cylinder> cylinders;
  std::vector<Region> regions;
  Robot robot;
  TaskParams params;

  std::vector<const Region*> regions_of(RegionKind kind) const;
  std::size_t obstacle_count() const {
    return boxes.size() + spheres.size() + capsules.size() + cylinders.size();
  }
};

const char* to_string(RegionKind kind);

}  // namespace ropras3::planner
