// sim::world::World: one MJCF world file, loaded, checked against the world-file contract
// (../shared/DESIGN.md) and described for both sides of the testbed.
//
// The environment steps `model()` (shared, never modified) and drives the robots through the
// ids in `robots()`; the planner reads `scene()`, the same world as plain data. A file that
// breaks the contract is refused with a WorldError naming the file, the element and the problem.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/scene.h"
#include "sim/world/world_error.h"

namespace ropras3::sim::world {

// One controllable robot body (the robot, or drone k) and its ids in the mjModel.
// Axis a (0 x, 1 y, 2 z) is present when joint[a] >= 0; 2-D robots have joint[2] == -1.
struct RobotHandle {
  std::string name;                         // "robot", "drone0" … "drone3"
  int body = -1;                            // mjOBJ_BODY id
  std::array<int, 3> joint{-1, -1, -1};     // slide joint ids (robot_x, robot_y, robot_z)
  std::array<int, 3> qpos_adr{-1, -1, -1};  // m->jnt_qposadr of each joint
  std::array<int, 3> dof_adr{-1, -1, -1};   // m->jnt_dofadr of each joint
  std::array<int, 3> actuator{-1, -1, -1};  // position actuators of the same names
  std::vector<int> geoms;                   // the body's colliding geoms (contype|conaffinity != 0)
  Eigen::Vector3d home = Eigen::Vector3d::Zero();  // body_pos: position with all joints at 0
  int dims() const { return joint[2] >= 0 ? 3 : 2; }
};

class World {
 public:
  // Load, compile and check `path`. Throws WorldError (file, element, problem).
  //
  // `overrides` set optional <custom> entries (scene().params.extra: planner and scenario
  // knobs such as tree_depth or progressive_widening) as if the file had them, so a run can
  // vary one without a copy of the world; the task's own parameters (step_size, slip_prob,
  // rewards, noise, horizon, discount, bounds, scenario) are refused: edit the file for those.
  static World load(const std::string& path, const std::map<std::string, double>& overrides = {});

  const mjModel* model() const { return model_.get(); }
  std::shared_ptr<const mjModel> shared_model() const { return model_; }
  const std::string& path() const { return path_; }

  // The planner's view: obstacles, regions, robot shape, bounds and task parameters.
  const planner::Scene& scene() const { return scene_; }
  const planner::TaskParams& params() const { return scene_.params; }
  std::vector<const planner::Region*> regions(planner::RegionKind kind) const {
    return scene_.regions_of(kind);
  }
  // Site id of a region of scene().regions (same order), for moving or colouring it.
  int region_site(std::size_t region_index) const { return region_sites_[region_index]; }

  // The robot (size 1) or the drone team drone0…drone3 (size 4), in that order.
  const std::vector<RobotHandle>& robots() const { return robots_; }
  // The mocap body `target` of drone worlds: body id and mocap index, -1 when there is none.
  int target_body() const { return target_body_; }
  int target_mocap() const { return target_mocap_; }

  // The keyframe `home` (robots, and the target, at their starting places) or -1 if absent;
  // reset with mj_resetDataKeyframe(model(), d, home_key()).
  int home_key() const { return home_key_; }

  // Whether geom g is an obstacle of the contract (colliding, not on a robot or the target).
  bool is_obstacle_geom(int g) const { return obstacle_geom_[std::size_t(g)]; }
  // Index into robots() of the robot owning geom g, or -1.
  int robot_of_geom(int g) const { return geom_robot_[std::size_t(g)]; }

 private:
  World() = default;
  std::string path_;
  std::shared_ptr<const mjModel> model_;
  planner::Scene scene_;
  std::vector<int> region_sites_;
  std::vector<RobotHandle> robots_;
  int target_body_ = -1;
  int target_mocap_ = -1;
  int home_key_ = -1;
  std::vector<bool> obstacle_geom_;
  std::vector<int> geom_robot_;
};

// Runs f() and returns what it returns; a std::invalid_argument it throws (an optional world
// entry out of range, naming the entry) comes out with the world file's name in front.
template <class F>
auto naming_file(const World& world, F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(world.path() + ": " + e.what());
  }
}

}  // namespace ropras3::sim::world
