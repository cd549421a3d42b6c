// Builds the overlay of each frame from the episode's step records (as run_episode passes them
// to its on_substep/on_step hooks), so rendering needs no planner types: belief particles
// (coloured by their recorded weights), each robot's part of the macro action still to execute
// (from the robot's true position), the last reading (at what was sensed, from the robot that
// sensed it), a chased target's believed position and spread, and the status line.
#pragma once

#include <string>
#include <vector>

#include "sim/experiment/record.h"
#include "sim/render/overlay.h"

namespace ropras3::sim::experiment {

class StepOverlay {
 public:
  // `planner` is shown in the status line; `step_size` turns moves into the plan's polyline;
  // 2-D worlds draw at height `plane_z`. `start`: the robots' true positions when the episode
  // starts (the first plan is drawn from them).
  StepOverlay(std::string planner, double step_size, double plane_z, const Positions& start = {});

  // During a step's sub-steps: its record so far (belief before the update, the plan when
  // the step starts one).
  const render::OverlayData& during(const StepRecord& step);
  // After the step: its full record (true position, reward, observation).
  const render::OverlayData& after(const StepRecord& step);
  // The episode's end: the status line shows the outcome.
  const render::OverlayData& finished(const std::string& outcome);

  const render::OverlayData& current() const { return o_; }

 private:
  void set_plan(const PlanRecord& plan);
  void set_truth(const Positions& p);
  render::Reading reading_of(const StepRecord& step) const;

  double step_size_, plane_z_;
  render::OverlayData o_;
  int plan_start_t_ = 0;                                // the step at which the shown plan began
  std::vector<std::vector<planner::Move>> plan_moves_;  // the shown plan's moves, per robot
  std::vector<Eigen::Vector3d> true_robots_;            // the robots' last known true positions
  bool have_true_ = false;
};

}  // namespace ropras3::sim::experiment
