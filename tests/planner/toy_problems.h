// Hand-made problems whose right answers are known, for the solver behaviour tests: a
// one-decision bandit (exact action values, every first move recorded) and a recording SBMP
// (every query's start, goal and answer), so a test sees what a solver did, not only what it
// returned.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "planner/heuristics/value.h"
#include "planner/pomdp/model.h"
#include "planner/scene.h"
#include "planner/solvers/solver.h"

namespace ropras3::planner::testing {

// One decision: from the start (x[0] = 0) move m pays reward[m] and lands in x[0] = m + 1, a
// state worth leaf[m] (BanditLeaf); with `terminal` the episode ends there, else the landing
// state is absorbing at no cost. There are no readings, so each action has one outcome and
// one history child. Every move made from the start is appended to `log` when one is given
// (the tests are single-threaded).
class Bandit final : public pomdp::Model {
 public:
  Bandit(const Scene& scene, std::vector<double> reward, bool terminal,
         std::vector<Move>* log = nullptr)
      : Model(scene), reward_(std::move(reward)), terminal_(terminal), log_(log) {}
  std::string name() const override { return "bandit"; }
  int state_dims() const override { return 1; }
  Eigen::Vector3d robot_position(const pomdp::State& s, int) const override {
    return {s.x[0], 0, scene_.robot.fixed_z};
  }
  void set_robot_position(pomdp::State& s, int, const Eigen::Vector3d& p) const override {
    s.x[0] = p.x();
  }
  Eigen::Vector3d uncertain_position(const pomdp::State& s) const override {
    return robot_position(s, 0);
  }
  pomdp::Step step(const pomdp::State& s, std::span<const Move> joint, Rng& rng) const override {
    pomdp::State next = s;
    next.t = s.t + 1;
    double reward = 0;
    if (s.x[0] == 0) {
      next.x[0] = joint[0] + 1;
      next.terminal = terminal_;
      reward = reward_[joint[0]];
      if (log_) log_->push_back(joint[0]);
    }
    pomdp::Step st = arrive(next, rng);
    st.reward = reward;
    return st;
  }
  pomdp::Step arrive(const pomdp::State& next, Rng&) const override {
    pomdp::Step st;
    st.next = next;
    st.obs.terminal = next.terminal;
    return st;
  }
  double log_likelihood(const pomdp::Observation&, const pomdp::State&) const override { return 0; }
  pomdp::State sample_initial(Rng&) const override { return {}; }

 private:
  std::vector<double> reward_;
  bool terminal_;
  std::vector<Move>* log_;
};

// The bandit's leaf values: leaf[m] after move m, 0 at the start.
class BanditLeaf final : public heuristics::ValueHeuristic {
 public:
  explicit BanditLeaf(std::vector<double> leaf) : leaf_(std::move(leaf)) {}
  double value(const pomdp::State& s, Rng&) const override {
    return s.x[0] == 0 ? 0.0 : leaf_[std::size_t(s.x[0]) - 1];
  }

 private:
  std::vector<double> leaf_;
};

// The bandit's scene: a robot of `dims` (2: four moves, 3: six), discount 0.99.
inline Scene bandit_scene(int dims = 2) {
  Scene s;
  s.bounds.hi = {10, 10, 10};
  s.robot.dims = dims;
  s.params.discount = 0.99;
  return s;
}

// Wraps an SBMP and records every query: where from, where to, the step cap and the answer.
struct SbmpQuery {
  Eigen::Vector3d start, goal;
  int max_steps = 0;
  solvers::SbmpResult result;
};
inline solvers::PlanFn recording(solvers::PlanFn inner, std::vector<SbmpQuery>& log) {
  return [inner = std::move(inner), &log](const Eigen::Vector3d& s, const Eigen::Vector3d& g,
                                          Rng& rng, int k, const Deadline& d) {
    solvers::SbmpResult r = inner(s, g, rng, k, d);
    log.push_back({s, g, k, r});
    return r;
  };
}

}  // namespace ropras3::planner::testing
