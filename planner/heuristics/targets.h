// Sampling heuristics (the paper's SamplingHeuristic): where SampleMacroActionSBMP sends the
// robot from a sampled particle. One target per robot; the SBMP then plans towards it.
//
//  uniform  - a goal with probability goal_prob, else an informative region chosen uniformly;
//  distance - a goal with probability goal_prob, else an informative region with probability
//             inversely proportional to its distance from the robot (1 / (d + step));
//  entropy  - a goal with probability 1 - H (H: the node's uncertainty, pomdp::Uncertainty), else
//  an
//             informative region as `distance` does;
//  drone    - a team chasing a target (Model::tracks_target, Drone Tag): the robot nearest
//             the particle's target heads for it, the others for uniformly sampled free
//             positions (with intercept_prob, one of them for where the fleeing target comes
//             back in through the boundary).
// Any of them with epsilon > 0: with probability epsilon every target is a uniformly sampled
// free configuration instead (the paper's epsilon-exploration ablation).
// Goal and informative targets are uniform points of the region that are free (rejection;
// a free point of the region found at construction when no draw is). Informative regions are
// the landmarks and lights that have a free point at all.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "planner/pomdp/model.h"
#include "planner/random.h"

namespace ropras3::planner::heuristics {

struct TargetOptions {
  double goal_prob = 0.5;
  double epsilon = 0;
  // drone: with this probability the robot nearest Model::interception_point (other than the
  // chaser) heads there instead of for a uniform free position (world entry `intercept_prob`;
  // 0 is the paper's heuristic). Drone Tag at 8000 simulations: 24/30 with 0, 30/30 with 0.5.
  double intercept_prob = 0.5;
};

class TargetSampler {
 public:
  // Throws std::invalid_argument when the scene has no goal (or, for drone, no target to chase).
  TargetSampler(const pomdp::Model& model, pomdp::FreeSpace free, std::string kind,
                TargetOptions options);

  const std::string& kind() const { return kind_; }
  bool uses_entropy() const { return kind_ == "entropy"; }
  // Writes model.robots() targets for the robots of state s (entropy: of the history node).
  void sample(const pomdp::State& s, double entropy, Rng& rng,
              std::vector<Eigen::Vector3d>& targets) const;

  // Building blocks, public for tests and B-VAMP.
  Eigen::Vector3d point_in(const Region& r, Rng& rng) const;
  Eigen::Vector3d free_point(Rng& rng) const;
  const std::vector<const Region*>& goals() const { return goals_; }
  const std::vector<const Region*>& informative() const { return informative_; }

  static const std::vector<std::string>& kinds();

 private:
  const Region& informative_by_distance(const Eigen::Vector3d& p, Rng& rng) const;
  Eigen::Vector3d draw_in(const Region& r, Rng& rng) const;  // uniform in r, free or not
  Eigen::Vector3d centre_of(const Region& r) const;
  Eigen::Vector3d goal_or_informative(const Eigen::Vector3d& p, double goal_prob, bool by_dist,
                                      Rng& rng) const;
  const pomdp::Model& model_;
  pomdp::FreeSpace free_;
  std::string kind_;
  TargetOptions options_;
  bool planar_;
  std::vector<const Region*> goals_, informative_;
  std::unordered_map<const Region*, Eigen::Vector3d> anchors_;
};

}  // namespace ropras3::planner::heuristics
