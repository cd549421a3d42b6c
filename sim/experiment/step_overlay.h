// Builds the overlay of each frame from the episode's per-step records (sim::run_episode's
// `trajectory` entries, as passed to its on_substep/on_step hooks), so recording needs no
// planner types: belief particles, the macro action still to execute, the last reading, the
// drone target's believed position and the status line.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "sim/render/overlay.h"

namespace ropras3::sim::experiment {

class StepOverlay {
 public:
  // `planner` is shown in the status line; `step_size` turns move letters into the plan's
  // polyline; 2-D worlds draw at height `plane_z`; `drone_tag` shows the belief as the
  // target's believed position.
  StepOverlay(std::string planner, double step_size, double plane_z, bool drone_tag);

  // During a step's sub-steps: its record so far (belief before the update, the plan when
  // the step starts one).
  const render::OverlayData& during(const nlohmann::json& step);
  // After the step: its full record (true position, reward, observation).
  const render::OverlayData& after(const nlohmann::json& step);
  // The episode's end: the status line shows the outcome.
  const render::OverlayData& finished(const std::string& outcome);

  const render::OverlayData& current() const { return o_; }

 private:
  Eigen::Vector3d point(const nlohmann::json& a) const;
  void set_plan(const nlohmann::json& plan, const Eigen::Vector3d& from);

  double step_size_, plane_z_;
  bool drone_tag_;
  render::OverlayData o_;
  int plan_start_t_ = 0;  // the step at which the shown plan began
  std::vector<Eigen::Vector3d> full_plan_;
  Eigen::Vector3d last_true_ = Eigen::Vector3d::Zero();
  bool have_true_ = false;
};

}  // namespace ropras3::sim::experiment
