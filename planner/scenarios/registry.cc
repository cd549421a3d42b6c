// The scenario registry: the one list of the scenarios the planner knows.
#include <fmt/format.h>

#include <stdexcept>

#include "planner/scenarios/scenario.h"

namespace ropras3::planner::scenarios {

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
  for (const Scenario* s : registry())
    if (s->name() == name) return *s;
  throw std::invalid_argument(
      fmt::format("unknown scenario \"{}\" (valid: {})", name, fmt::join(names(), ", ")));
}

std::vector<std::string> names() {
  std::vector<std::string> out;
  for (const Scenario* s : registry()) out.push_back(s->name());
  return out;
}

std::unique_ptr<pomdp::Model> make_model(const Scene& scene, const pomdp::FreeSpace& free) {
  return find(scene.params.scenario).make_model(scene, free);
}

}  // namespace ropras3::planner::scenarios
