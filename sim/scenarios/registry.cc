// The simulator's scenario registry, and what every scenario shares.
#include <fmt/format.h>

#include <stdexcept>
#include <vector>

#include "planner/pomdp/rules.h"
#include "sim/scenarios/scenario.h"

namespace ropras3::sim::scenarios {

// Each defined in the scenario's own file.
const Scenario& lightdark();
const Scenario& navigation();
const Scenario& dronetag();

namespace {

const std::vector<const Scenario*>& registry() {
  static const std::vector<const Scenario*> all{&lightdark(), &navigation(), &dronetag()};
  return all;
}

}  // namespace

const Scenario& find(const std::string& name) {
  std::vector<std::string> names;
  for (const Scenario* s : registry()) {
    if (s->name() == name) return *s;
    names.push_back(s->name());
  }
  throw std::invalid_argument(
      fmt::format("unknown scenario \"{}\" (valid: {})", name, fmt::join(names, ", ")));
}

const Scenario& of(const world::World& world) {
  return find(world.params().scenario);
}

const planner::scenarios::Scenario& Scenario::planning() const {
  return planner::scenarios::find(name());
}

Outcome Scenario::outcome(const planner::pomdp::Model& model, const planner::pomdp::State& s,
                          double) const {
  namespace rules = planner::pomdp::rules;
  const Eigen::Vector3d pos = model.robot_position(s, 0);
  const bool planar = model.robot_dims() == 2;
  if (rules::in_any(model.scene().regions_of(planner::RegionKind::Goal), pos, planar))
    return {"goal", true};
  if (rules::in_any(model.scene().regions_of(planner::RegionKind::Danger), pos, planar))
    return {"danger", false};
  return {"timeout", false};
}

double plan_seconds(const world::World& world) {
  try {
    return world.params().extra_or("plan_seconds", of(world).plan_seconds(), 1e-3, 3600);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(world.path() + ": " + e.what());
  }
}

render::CameraPreset camera_for(const planner::Scene& scene, render::CameraPreset preset) {
  return preset == render::CameraPreset::Auto ? find(scene.params.scenario).camera(scene) : preset;
}

std::optional<render::Extent> camera_focus(const planner::Scene& scene) {
  return find(scene.params.scenario).camera_focus(scene);
}

}  // namespace ropras3::sim::scenarios
