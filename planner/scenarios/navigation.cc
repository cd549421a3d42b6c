// Navigation (Maze2D, Random3D): one robot on slipping cardinal moves, position readings in
// landmarks, a goal and danger zones. Its leaf value reads a distance field over the move
// lattice from the first spawn.
#include "planner/scenarios/navigation_model.h"
#include "planner/scenarios/scenario.h"

namespace ropras3::planner::scenarios {
namespace {

class Navigation final : public Scenario {
 public:
  std::string name() const override { return "navigation"; }
  WorldNeeds needs() const override { return {false, {RegionKind::Goal, RegionKind::Spawn}}; }
  std::unique_ptr<pomdp::Model> make_model(const Scene& scene,
                                           const pomdp::FreeSpace& free) const override {
    return std::make_unique<NavigationModel>(scene, free);
  }
  solvers::SolverOptions default_options() const override {
    solvers::SolverOptions o;
    o.depth = 6;
    o.max_macro_steps = 10;
    o.primitive_depth = 40;
    return o;
  }
  bool leaf_reads_band() const override { return true; }
  LeafValue leaf_value(const pomdp::Model& m, const LeafSpaces& spaces) const override {
    LeafValue leaf;
    const auto spawns = m.scene().regions_of(RegionKind::Spawn);
    Eigen::Vector3d anchor = spawns.front()->center;
    if (m.robot_dims() == 2) anchor.z() = m.scene().robot.fixed_z;
    // Keep-out band cells are filled in through the band's space (distance_field.h).
    leaf.field = std::make_unique<heuristics::DistanceField>(
        m.scene(), anchor, spaces.reference.step_valid, spaces.band.step_valid);
    const heuristics::DistanceField* f = leaf.field.get();
    leaf.moves = [f](const Eigen::Vector3d& p) { return f->moves_to_goal(p); };
    // The landmarks a lost robot can localise at on its way: not one that holds the goal (as
    // the Figure 1(b) maze's does), which only the way to the goal itself reaches.
    std::vector<const Region*> on_the_way;
    for (const Region* l : m.scene().regions_of(RegionKind::Landmark)) {
      bool holds_goal = false;
      for (const Region* g : m.scene().regions_of(RegionKind::Goal)) {
        Eigen::Vector3d c = g->center;
        if (m.robot_dims() == 2) c.z() = l->center.z();
        holds_goal = holds_goal || l->contains(c);
      }
      if (!holds_goal) on_the_way.push_back(l);
    }
    if (!on_the_way.empty()) {
      leaf.via_field =
          std::make_unique<heuristics::DistanceField>(heuristics::DistanceField::through(
              m.scene(), on_the_way, *f, spaces.reference.step_valid, spaces.band.step_valid));
      const heuristics::DistanceField* via = leaf.via_field.get();
      leaf.via_landmark = [via](const Eigen::Vector3d& p) { return via->moves_to_goal(p); };
    }
    return leaf;
  }
};

}  // namespace

const Scenario& navigation() {
  static const Navigation scenario;
  return scenario;
}

}  // namespace ropras3::planner::scenarios
