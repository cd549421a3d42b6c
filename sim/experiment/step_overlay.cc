#include "sim/experiment/step_overlay.h"

#include <algorithm>

namespace ropras3::sim::experiment {

using nlohmann::json;

StepOverlay::StepOverlay(std::string planner, double step_size, double plane_z, bool drone_tag)
    : step_size_(step_size), plane_z_(plane_z), drone_tag_(drone_tag) {
  o_.planner = std::move(planner);
  o_.outcome = "running";
  o_.step = 0;
}

Eigen::Vector3d StepOverlay::point(const json& a) const {
  Eigen::Vector3d p(0, 0, plane_z_);
  if (!a.is_array()) return p;
  for (std::size_t i = 0; i < std::min<std::size_t>(a.size(), 3); ++i)
    p[int(i)] = a[i].get<double>();
  if (a.size() < 3) p.z() = plane_z_;
  return p;
}

void StepOverlay::set_plan(const json& plan, const Eigen::Vector3d& from) {
  // The macro action as move letters, robot 0's moves every `robots` letters.
  const std::string macro = plan.value("macro", "");
  const int robots = std::max(1, plan.value("robots", 1));
  full_plan_ = {from};
  Eigen::Vector3d p = from;
  for (std::size_t i = 0; i < macro.size(); i += std::size_t(robots)) {
    const std::string letters = "EWNSUD";
    const auto k = letters.find(macro[i]);
    if (k == std::string::npos) continue;
    p[int(k / 2)] += (k % 2 == 0 ? 1.0 : -1.0) * step_size_;
    full_plan_.push_back(p);
  }
}

const render::OverlayData& StepOverlay::during(const json& step) {
  const int t = step.value("t", o_.step);
  o_.step = t;
  if (step.contains("belief")) {
    const json& b = step["belief"];
    o_.particles.clear();
    o_.weights.clear();  // the record samples particles by weight: draw them alike
    if (b.contains("particles") && !drone_tag_)
      for (const json& p : b["particles"]) o_.particles.push_back(point(p));
    if (drone_tag_ && b.contains("mean")) {
      o_.target_belief = point(b["mean"]);
      const Eigen::Vector3d s = point(b.value("spread", json::array({0, 0, 0})));
      o_.target_spread = std::sqrt(s.x() * s.x() + s.y() * s.y());
      if (b.contains("particles"))
        for (const json& p : b["particles"]) o_.particles.push_back(point(p));
    }
  }
  if (step.contains("plan")) {
    Eigen::Vector3d from = have_true_ ? last_true_ : Eigen::Vector3d(0, 0, plane_z_);
    if (!have_true_ && step.contains("belief") && !drone_tag_)
      from = point(step["belief"].value("mean", json()));
    set_plan(step["plan"], from);
    plan_start_t_ = t;
  }
  // Show what is left of the macro action: from the current step's start on.
  const std::size_t done = std::size_t(std::max(0, t - plan_start_t_));
  o_.plan.assign(full_plan_.begin() + std::ptrdiff_t(std::min(done, full_plan_.size())),
                 full_plan_.end());
  return o_;
}

const render::OverlayData& StepOverlay::after(const json& step) {
  during(step);
  o_.reward += step.value("reward", 0.0);
  o_.step = step.value("t", o_.step) + 1;
  if (step.contains("true") && step["true"].contains("robots") && !step["true"]["robots"].empty()) {
    last_true_ = point(step["true"]["robots"][0]);
    have_true_ = true;
  }
  o_.readings.clear();
  const json obs = step.value("obs", json::object());
  if (obs.value("reading", false) && obs.contains("v")) {
    render::Reading r;
    r.value = point(obs["v"]);
    if (have_true_) r.sensor = last_true_;
    o_.readings.push_back(r);
  }
  return o_;
}

const render::OverlayData& StepOverlay::finished(const std::string& outcome) {
  o_.outcome = outcome;
  return o_;
}

}  // namespace ropras3::sim::experiment
