// DroneTagModel: Multi-Drone Tag. robot.count drones (four) on 3-D cardinal moves (no slip;
// a move that is not free leaves the drone in place) and one target that flees, wanders and
// teleports by rules::target_step. Capture (a drone within capture_radius) ends the episode
// with goal_reward. The drones know their own positions: an observation carries them in
// v[0 .. 3*count) and, when a drone senses the target, the shared noisy target reading after
// them. State x: drone i at x[3i .. 3i+3), the target at x[3*count .. 3*count+3).
#pragma once

#include <string>
#include <vector>

#include "planner/pomdp/model.h"
#include "planner/scenarios/dronetag_rules.h"

namespace ropras3::planner::scenarios {

// The scenario models speak the POMDP core's vocabulary.
using pomdp::FreeSpace;
using pomdp::Model;
using pomdp::Observation;
using pomdp::ObsKey;
using pomdp::State;
using pomdp::Step;

// Where the drones start: the centres of the first robot.count spawn regions (by name) when
// the scene has that many, else a square of side 1.5 around the map's centre at mid-height.
// `spawn` names the spawn region a start came from ("" for the square). World loading checks
// these starts (sim/world/task_checks.h); the model starts from them.
struct DroneStart {
  Eigen::Vector3d at;
  std::string spawn;
};
std::vector<DroneStart> drone_starts(const Scene& scene);

class DroneTagModel final : public Model {
 public:
  // Drone starts: the centres of the first robot.count spawn regions (by name) when there are
  // that many, else a square of side 1.5 around the map's centre at mid-height. Throws
  // std::invalid_argument unless robot.dims == 3 and 1 <= robot.count <= 4.
  DroneTagModel(const Scene& scene, FreeSpace free);

  std::string name() const override { return "dronetag"; }
  int state_dims() const override { return 3 * robots() + 3; }
  Eigen::Vector3d robot_position(const State& s, int r) const override;
  Eigen::Vector3d target_position(const State& s) const;
  void set_robot_position(State& s, int r, const Eigen::Vector3d& p) const override {
    for (int a = 0; a < 3; ++a) s.x[std::size_t(3 * r + a)] = p[a];
  }
  void set_target_position(State& s, const Eigen::Vector3d& p) const {
    for (int a = 0; a < 3; ++a) s.x[std::size_t(3 * robots() + a)] = p[a];
  }
  Eigen::Vector3d uncertain_position(const State& s) const override { return target_position(s); }
  bool tracks_target() const override { return true; }
  bool interception_point(const State& s, Eigen::Vector3d& out) const override;
  Step step(const State& s, std::span<const Move> joint, Rng& rng) const override;
  Step arrive(const State& next, Rng& rng) const override;
  double log_likelihood(const Observation& o, const State& next) const override;
  void condition(State& s, const Observation& o) const override;
  void reseed(State& s, const Observation& o, Rng& rng) const override;
  // Drones at their starts; the target uniform over free space.
  State sample_initial(Rng& rng) const override;
  // Only the target reading labels the tree (the drones' positions follow from the actions).
  ObsKey key(const Observation& o) const override;

  void set_drone_starts(const std::vector<Eigen::Vector3d>& starts);
  const std::vector<Eigen::Vector3d>& drone_starts() const { return starts_; }
  const rules::DroneTagRules& rules() const { return rules_; }
  const FreeSpace& free_space() const { return free_; }

 private:
  FreeSpace free_;
  rules::DroneTagRules rules_;
  std::vector<Eigen::Vector3d> starts_;
};

}  // namespace ropras3::planner::scenarios
