// NavigationModel: Maze2D and Random3D. One robot on cardinal moves with slip; position
// readings inside landmarks; terminal goal and danger regions; a move that is not free leaves
// the robot in place. State x[0..dims) is the robot's position.
#pragma once

#include <vector>

#include "planner/pomdp/model.h"
#include "planner/pomdp/region_set.h"

namespace ropras3::planner::scenarios {

// The scenario models speak the POMDP core's vocabulary.
using pomdp::FreeSpace;
using pomdp::Model;
using pomdp::Observation;
using pomdp::ObsKey;
using pomdp::State;
using pomdp::Step;

class NavigationModel final : public Model {
 public:
  // Throws std::invalid_argument when the scene has no goal or no spawn region, or a robot
  // count other than one, or free has no step_valid.
  NavigationModel(const Scene& scene, FreeSpace free);

  std::string name() const override { return "navigation"; }
  // Ten steps: a robot that slips for a hundred moves drifts several steps even between
  // readings, so with two steps every belief that has left a landmark reads as fully unsure and
  // the entropy heuristic sends nearly every proposal back to a landmark; the goal was seldom
  // planned for (planner/README.md, "How unsure is the belief", gives the measurements).
  double default_localisation_radius() const override { return 10 * params().step_size; }
  int state_dims() const override { return robot_dims(); }
  Eigen::Vector3d robot_position(const State& s, int r) const override;
  void set_robot_position(State& s, int, const Eigen::Vector3d& p) const override {
    set_position(s, p);
  }
  Eigen::Vector3d uncertain_position(const State& s) const override { return robot_position(s, 0); }
  Step step(const State& s, std::span<const Move> joint, Rng& rng) const override;
  Step arrive(const State& next, Rng& rng) const override;
  State transition(const State& s, std::span<const Move> joint, Rng& rng) const override;
  double log_likelihood(const Observation& o, const State& next) const override;
  // Uniform over the spawn regions (one drawn uniformly, then a free lattice-aligned point in
  // it: the region's centre moved by whole steps).
  State sample_initial(Rng& rng) const override;

  // The move a commanded move turns into (slip), and the state after making `actual`.
  State apply(const State& s, Move actual) const;
  Observation observe(const State& s, Rng& rng) const;
  bool in_landmark(const Eigen::Vector3d& p) const;
  const FreeSpace& free_space() const { return free_; }

 private:
  void set_position(State& s, const Eigen::Vector3d& p) const;
  FreeSpace free_;
  bool planar_;
  std::vector<const Region*> goals_, dangers_, landmarks_, spawns_;
  pomdp::RegionSet goal_set_, danger_set_, landmark_set_;  // the same, for the step's tests
};

}  // namespace ropras3::planner::scenarios
