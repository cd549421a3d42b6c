// planner::scenarios::Scenario: what the planner knows of one scenario family (Light-Dark,
// navigation, Drone Tag) in one object, registered once under the name a world file gives in
// its `scenario` text. The model factory, the solver kit and the world loader ask the scenario
// of a scene; nothing else tells scenarios apart. The simulator's half of a scenario
// (sim/scenarios/) is registered under the same name.
//
// A fourth scenario is one file here (its Scenario, model and rules), one in sim/scenarios/,
// and one line in each registry.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "planner/heuristics/distance_field.h"
#include "planner/heuristics/value.h"
#include "planner/pomdp/model.h"
#include "planner/scene.h"
#include "planner/solvers/solver.h"

namespace ropras3::planner::scenarios {

// How the kit values a leaf of the belief tree in a scenario.
struct LeafValue {
  // Goal-reaching scenarios: primitive moves from a position to the goal. The kit builds the
  // discounted goal value from them (heuristics::GoalDistanceValue), or a rollout down them.
  heuristics::MovesToGoal moves;
  double horizon_reward = 0;  // paid when the horizon ends an episode (see GoalDistanceValue)
  std::unique_ptr<heuristics::DistanceField> field;  // what `moves` reads, when it needs one
  // Where the scenario has landmarks: the moves to the goal by way of one (for
  // heuristics::LandmarkDetourValue), and the field it reads. Empty otherwise.
  heuristics::MovesToGoal via_landmark;
  std::unique_ptr<heuristics::DistanceField> via_field;
  // Other scenarios: their own leaf value, used as it is.
  std::shared_ptr<const heuristics::ValueHeuristic> value;
};

// The free spaces a leaf value may read, made by the kit.
struct LeafSpaces {
  pomdp::FreeSpace reference;  // the reference policy's: danger zones kept out
  // The keep-out band's: danger zones themselves kept out but not the margin around them
  // (empty unless the scenario's leaf_reads_band() and the world keeps the band, keepout_band).
  pomdp::FreeSpace band;
};

// What a world file of the scenario must hold beyond the contract (checked on loading).
struct WorldNeeds {
  bool team = false;                // the drones drone0…drone3 and a target, not one robot
  std::vector<RegionKind> regions;  // at least one region of each of these kinds
};

class Scenario {
 public:
  virtual ~Scenario() = default;
  // The world file's `scenario` text.
  virtual std::string name() const = 0;
  virtual WorldNeeds needs() const = 0;
  // The generative model of a scene of this scenario. Throws std::invalid_argument when the
  // scene does not fit it.
  virtual std::unique_ptr<pomdp::Model> make_model(const Scene& scene,
                                                   const pomdp::FreeSpace& free) const = 0;
  // The sampling heuristic used when none is asked for.
  virtual std::string default_heuristic() const { return "entropy"; }
  // Solver options before the world's <custom> overrides (tree depth, macro length, depth of
  // the primitive-action solvers).
  virtual solvers::SolverOptions default_options() const = 0;
  // Whether leaf_value reads LeafSpaces::band (the kit builds it only then).
  virtual bool leaf_reads_band() const { return false; }
  // The leaf value for `model` (made by make_model), its world's entries read.
  virtual LeafValue leaf_value(const pomdp::Model& model, const LeafSpaces& spaces) const = 0;
};

// The scenario registered under `name`; throws std::invalid_argument listing the valid names.
const Scenario& find(const std::string& name);
// Every registered scenario's name, in registration order.
std::vector<std::string> names();
// The model of the scene's scenario (scene.params.scenario).
std::unique_ptr<pomdp::Model> make_model(const Scene& scene, const pomdp::FreeSpace& free);

}  // namespace ropras3::planner::scenarios
