// LightDarkModel: the discrete-action Light-Dark of the paper. Noise-free cardinal moves of
// step_size inside the x-y bounds; a position reading (sd obs_noise) only inside the light
// stripe; the goal (radius 0.5) ends the episode with goal_reward, and reaching max_steps
// ends it with timeout_reward (params.extra, default -100 as MAGIC). The episode's layout
// must have been drawn into the scene (rules::apply_lightdark_episode). State x = (x, y).
#pragma once

#include <vector>

#include "planner/pomdp/model.h"
#include "planner/pomdp/region_set.h"
#include "planner/scenarios/lightdark_rules.h"

namespace ropras3::planner::scenarios {

// The scenario models speak the POMDP core's vocabulary.
using pomdp::FreeSpace;
using pomdp::Model;
using pomdp::Observation;
using pomdp::ObsKey;
using pomdp::State;
using pomdp::Step;

class LightDarkModel final : public Model {
 public:
  // Throws std::invalid_argument when the scene lacks the episode's layout or a light region.
  explicit LightDarkModel(const Scene& scene);

  std::string name() const override { return "lightdark"; }
  int state_dims() const override { return 2; }
  Eigen::Vector3d robot_position(const State& s, int r) const override;
  void set_robot_position(State& s, int, const Eigen::Vector3d& p) const override {
    s.x[0] = p.x();
    s.x[1] = p.y();
  }
  Eigen::Vector3d uncertain_position(const State& s) const override { return robot_position(s, 0); }
  Step step(const State& s, std::span<const Move> joint, Rng& rng) const override;
  Step arrive(const State& next, Rng& rng) const override;
  double log_likelihood(const Observation& o, const State& next) const override;
  // Per axis N(start mean, start_sigma) inside the bounds (rules::draw_lightdark_start).
  State sample_initial(Rng& rng) const override;
  bool noise_free_motion() const override { return true; }

  bool lit(const Eigen::Vector3d& p) const { return light_set_.contains(p); }
  const rules::LightDarkEpisode& episode() const { return episode_; }
  double horizon_reward() const { return rules_.timeout_reward; }

 private:
  rules::LightDarkEpisode episode_;
  rules::LightDarkRules rules_;  // read once from the scene's params
  std::vector<const Region*> lights_, goals_;
  pomdp::RegionSet light_set_, goal_set_;  // the same, for the step's tests
};

}  // namespace ropras3::planner::scenarios
