// The scenario registry: each scenario is found by the name its worlds give, makes the model
// of that name, and the kit takes the scenario's defaults from it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planner/agent/kit.h"
#include "planner/scenarios/scenario.h"
#include "planner/solvers/lattice_planner.h"
#include "tests/planner/scene_builder.h"

namespace ropras3::planner::scenarios {
namespace {
using ::testing::HasSubstr;

TEST(Scenarios, EachIsFoundByItsNameAndMakesItsModel) {
  const std::vector<Scene> scenes = {testing::lightdark(), testing::small_maze(),
                                     testing::drone_arena()};
  ASSERT_EQ(names().size(), scenes.size());
  for (const Scene& scene : scenes) {
    const Scenario& s = find(scene.params.scenario);
    EXPECT_EQ(s.name(), scene.params.scenario);
    const auto model = make_model(scene, testing::box_free_space(scene, 0.1));
    EXPECT_EQ(model->name(), s.name());
    EXPECT_EQ(model->tracks_target(), s.needs().team) << s.name();
  }
}

TEST(Scenarios, UnknownNameIsRefusedWithTheValidOnes) {
  try {
    find("soccer");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("soccer"));
    for (const std::string& n : names()) EXPECT_THAT(e.what(), HasSubstr(n));
  }
}

TEST(Scenarios, KitTakesTheScenarioDefaultsAndTheWorldOverridesThem) {
  Scene scene = testing::drone_arena();
  const pomdp::FreeSpace free = testing::box_free_space(scene, 0.1);
  const agent::PlannerKit kit(scene, free, solvers::lattice_plan_fn(scene, free));
  EXPECT_EQ(kit.heuristic(), find("dronetag").default_heuristic());
  EXPECT_EQ(kit.default_options().depth, find("dronetag").default_options().depth);
  scene.params.extra["tree_depth"] = 7;
  const agent::PlannerKit tuned(scene, free, solvers::lattice_plan_fn(scene, free));
  EXPECT_EQ(tuned.default_options().depth, 7);
}

}  // namespace
}  // namespace ropras3::planner::scenarios
