// Model: the generative model G(s, a) of one scenario family, and what a particle filter
// needs from it (transition, observation likelihood).
//
// Built once per episode from a planner::Scene and read-only afterwards: every method is
// const and draws randomness only from the Rng passed in, so one model may be shared by
// solver threads. Free space comes from a FreeSpace (the motion core's checks, or a test's).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <span>
#include <string>

#include "planner/moves.h"
#include "planner/pomdp/state.h"
#include "planner/random.h"
#include "planner/scene.h"

namespace ropras3::planner::pomdp {

// Free-space queries for one robot of the scene's shape (the motion core's MotionPlanner
// provides both; tests pass lambdas). Must be safe to call from several threads at once.
struct FreeSpace {
  std::function<bool(const Eigen::Vector3d& q)> valid;
  // One primitive move from -> to (both ends and the segment between them free).
  std::function<bool(const Eigen::Vector3d& from, const Eigen::Vector3d& to)> step_valid;
};

// One primitive step of the generative model.
struct Step {
  State next;
  Observation obs;
  double reward = 0;
};

// A macro action run through the model: its discounted reward sum_k gamma^k r_k, the steps
// actually made (fewer than the macro's when a terminal state is reached) and the macro
// observation's key (see Model::macro_key).
struct MacroStep {
  State next;
  double reward = 0;
  int steps = 0;
  ObsKey key = 0;
  Observation last_reading;  // the last step's observation that carried a reading, if any
};

class Model {
 public:
  // Reads obs_resolution from params.extra (default: the larger of the step size and four
  // reading deviations, obs_noise).
  explicit Model(const Scene& scene);
  virtual ~Model() = default;
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  virtual std::string name() const = 0;
  // The belief spread counted as fully unsure by pomdp::Uncertainty when the world states no
  // `localisation_radius` (see belief.h). Two steps unless a scenario needs another scale.
  virtual double default_localisation_radius() const { return 2 * params().step_size; }
  int robots() const { return scene_.robot.count; }
  int robot_dims() const { return scene_.robot.dims; }
  int moves_per_robot() const { return 2 * robot_dims(); }
  // Used entries of State::x.
  virtual int state_dims() const = 0;

  // Robot r's configuration (z = robot.fixed_z for 2-D robots).
  virtual Eigen::Vector3d robot_position(const State& s, int r) const = 0;
  // Writes robot r's configuration into s (the inverse of robot_position; a 2-D robot's z is
  // ignored): how the environment turns MuJoCo's bodies into a State without knowing its layout.
  virtual void set_robot_position(State& s, int r, const Eigen::Vector3d& p) const = 0;
  // The part of the state the agent is unsure of, for entropy and summaries: the robot's
  // position, or the target's for Drone Tag.
  virtual Eigen::Vector3d uncertain_position(const State& s) const = 0;
  // Whether uncertain_position is a target's that the robots chase (Drone Tag's) rather than
  // robot 0's own: the pursuit heuristic needs one, and records show it apart from the robots.
  virtual bool tracks_target() const { return false; }
  // For a chased target: where a second robot could wait for it, by the task's rules, if it
  // keeps fleeing the robot nearest to it (Drone Tag: where it comes back in after teleporting
  // through the boundary). False where the task has no such place or the flight finds none.
  virtual bool interception_point(const State& /*s*/, Eigen::Vector3d& /*out*/) const {
    return false;
  }

  // One joint primitive action (robots() moves, robot 0 first) from a non-terminal state.
  virtual Step step(const State& s, std::span<const Move> joint, Rng& rng) const = 0;
  // Judges a state the robot(s) reached (positions and t set, terminal false), by the scenario's
  // rules: the step's reward, whether it is terminal, and the observation received there.
  // step() is the move followed by arrive(); the environment calls it on the true state read
  // from MuJoCo, so both sides reward and observe alike.
  virtual Step arrive(const State& next, Rng& rng) const = 0;
  // The transition alone (what a belief update propagates particles with).
  virtual State transition(const State& s, std::span<const Move> joint, Rng& rng) const {
    return step(s, joint, rng).next;
  }
  // log p(o | s'), for an observation received on arriving in s'. Never NaN; an observation
  // impossible under s' scores kImpossibleLogLikelihood rather than -infinity (see belief.h).
  virtual double log_likelihood(const Observation& o, const State& next) const = 0;
  // Overwrites the fully observed parts of s with o (the drones' own positions); the default
  // does nothing.
  virtual void condition(State& /*s*/, const Observation& /*o*/) const {}
  // Moves s's uncertain position onto the reading o carries, plus reading noise (the belief's
  // depletion remedy). The default treats v[0 .. n) as a reading of x[0 .. n).
  virtual void reseed(State& s, const Observation& o, Rng& rng) const;
  // Whether the transition is noise-free (Light-Dark's moves). Then the copies of one particle
  // stay one point for good, so a reading that leaves the belief on a handful of particles
  // re-seeds it around the reading (ParticleBelief::collapse_ess); slips (navigation) and the
  // target's random flight (Drone Tag) spread copies again by themselves.
  virtual bool noise_free_motion() const { return false; }
  // A draw from the initial belief (also the environment's true start where it has none).
  virtual State sample_initial(Rng& rng) const = 0;
  // The tree's label for one observation: equal for observations the planner treats as the
  // same. Readings are binned in cells of obs_resolution() centred on the move lattice
  // (key_origin(): the first spawn region's centre, else the origin), so the noisy readings of
  // one lattice point share one key.
  virtual ObsKey key(const Observation& o) const;
  double obs_resolution() const { return obs_resolution_; }
  const Eigen::Vector3d& key_origin() const { return key_origin_; }

  // Runs a macro action until its end or a terminal state. The macro observation is the
  // last reading received (rounded) and whether the run ended terminal: a long macro action
  // passing a landmark is summarised by its freshest reading, which keeps the tree's
  // branching finite while separating the histories that localised from those that did not.
  MacroStep step_macro(const State& s, const MacroAction& a, Rng& rng) const;

  double discount() const { return scene_.params.discount; }
  const Scene& scene() const { return scene_; }
  const TaskParams& params() const { return scene_.params; }

  static constexpr double kImpossibleLogLikelihood = -30.0;

 protected:
  Scene scene_;  // a copy: the model owns what it reads
  double obs_resolution_ = 1.0;
  Eigen::Vector3d key_origin_ = Eigen::Vector3d::Zero();
};

// Hash mixing for observation keys.
inline ObsKey mix_key(ObsKey h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  return h;
}

}  // namespace ropras3::planner::pomdp
