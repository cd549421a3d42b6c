// sim::world::World refuses worlds that break the contract, naming the file, the element and the
// problem. Each case is a small MJCF written to a temporary file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/world/world.h"
#include "world_test_util.h"

namespace ropras3::sim::world {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing::mini_world;
using testing::write_temp_world;

// The message of the WorldError that loading `path` raises ("" if it loads).
std::string refusal(const std::string& path) {
  try {
    World::load(path);
  } catch (const WorldError& e) {
    return e.what();
  }
  return "";
}

TEST(WorldErrors, MiniWorldLoads) {
  const World w = World::load(write_temp_world(mini_world("")));
  EXPECT_EQ(w.robots().size(), 1u);
  EXPECT_EQ(w.scene().params.scenario, "navigation");
}

TEST(WorldErrors, MissingFile) {
  EXPECT_THAT(refusal("/nonexistent/world.xml"),
              AllOf(HasSubstr("/nonexistent/world.xml"), HasSubstr("cannot be read")));
}

TEST(WorldErrors, MalformedXml) {
  const std::string path = write_temp_world("<mujoco><worldbody><geom type=\"box\"</mujoco>");
  EXPECT_THAT(refusal(path), AllOf(HasSubstr(path), HasSubstr("MJCF")));
}

TEST(WorldErrors, NoRobot) {
  const std::string path = write_temp_world(R"(<mujoco>
  <custom><text name="scenario" data="navigation"/><numeric name="bounds" data="0 0 0 1 1 1"/></custom>
  <worldbody><geom type="plane" size="1 1 0.1"/></worldbody></mujoco>)");
  EXPECT_THAT(refusal(path),
              AllOf(HasSubstr(path), HasSubstr("body 'robot'"), HasSubstr("missing")));
}

TEST(WorldErrors, UnknownScenario) {
  const std::string path = write_temp_world(mini_world("", "", "soccer"));
  EXPECT_THAT(refusal(path), AllOf(HasSubstr(path), HasSubstr("custom text 'scenario'"),
                                   HasSubstr("unknown scenario 'soccer'")));
}

TEST(WorldErrors, MissingScenario) {
  std::string xml = mini_world("");
  xml.erase(xml.find("<text name=\"scenario\""),
            std::string(R"(<text name="scenario" data="navigation"/>)").size());
  EXPECT_THAT(refusal(write_temp_world(xml)), HasSubstr("'scenario': missing"));
}

TEST(WorldErrors, UnsupportedRegionShape) {
  const std::string path = write_temp_world(
      mini_world(R"(<site name="landmark3" type="capsule" pos="5 5 0.5" size="0.5 0.5"/>)"));
  EXPECT_THAT(refusal(path), AllOf(HasSubstr(path), HasSubstr("site 'landmark3'"),
                                   HasSubstr("region shape not supported")));
}

TEST(WorldErrors, RegionBelowTheRobot) {
  const std::string path = write_temp_world(
      mini_world(R"(<site name="danger0" type="box" pos="5 5 2" size="1 1 0.2"/>)"));
  EXPECT_THAT(refusal(path),
              AllOf(HasSubstr("site 'danger0'"), HasSubstr("span the robot's height")));
}

struct RangeCase {
  const char* entry;
  const char* expect;
};

class WorldParamRange : public ::testing::TestWithParam<RangeCase> {};

TEST_P(WorldParamRange, OutOfRangeIsRefusedByName) {
  const std::string path = write_temp_world(mini_world("", GetParam().entry));
  EXPECT_THAT(refusal(path), AllOf(HasSubstr(path), HasSubstr(GetParam().expect)));
}

INSTANTIATE_TEST_SUITE_P(Params, WorldParamRange,
                         ::testing::Values(RangeCase{R"(<numeric name="slip_prob" data="1.5"/>)",
                                                     "'slip_prob': 1.5 must be in [0, 1]"},
                                           RangeCase{R"(<numeric name="slip_prob" data="-0.1"/>)",
                                                     "'slip_prob': -0.1 must be in [0, 1]"},
                                           RangeCase{R"(<numeric name="discount" data="0"/>)",
                                                     "'discount': 0 must be in (0, 1]"},
                                           RangeCase{R"(<numeric name="discount" data="1.01"/>)",
                                                     "'discount': 1.01 must be in (0, 1]"},
                                           RangeCase{R"(<numeric name="step_size" data="0"/>)",
                                                     "'step_size': 0 must be > 0"},
                                           RangeCase{R"(<numeric name="obs_noise" data="-1"/>)",
                                                     "'obs_noise': -1 must be >= 0"},
                                           RangeCase{R"(<numeric name="max_steps" data="10.5"/>)",
                                                     "'max_steps': 10.5 must be a whole number"},
                                           RangeCase{R"(<numeric name="goal_reward" data="1 2"/>)",
                                                     "'goal_reward': has 2 values, expected 1"}));

TEST(WorldErrors, MissingBounds) {
  std::string xml = mini_world("");
  xml.erase(xml.find("<numeric name=\"bounds\""),
            std::string(R"(<numeric name="bounds" data="0 0 0 10 10 1"/>)").size());
  EXPECT_THAT(refusal(write_temp_world(xml)), HasSubstr("custom numeric 'bounds': missing"));
}

TEST(WorldErrors, MissingActuator) {
  std::string xml = mini_world("");
  xml.erase(xml.find(R"(<position name="robot_y")"),
            std::string(R"(<position name="robot_y" joint="robot_y" kp="400"/>)").size());
  EXPECT_THAT(refusal(write_temp_world(xml)),
              AllOf(HasSubstr("actuator 'robot_y'"), HasSubstr("missing")));
}

TEST(WorldErrors, RobotMustSitAtTheOrigin) {
  std::string xml = mini_world("");
  xml.replace(xml.find(R"(<body name="robot" pos="0 0 0.5">)"), 34,
              R"(<body name="robot" pos="1 0 0.5">)");
  EXPECT_THAT(refusal(write_temp_world(xml)),
              AllOf(HasSubstr("body 'robot'"), HasSubstr("x = y = 0")));
}

TEST(WorldErrors, RobotShapeMustBeBoxOrSphere) {
  const std::string path = write_temp_world(mini_world(
      "", "", "navigation", R"(<geom name="rod" type="capsule" size="0.2 0.3" mass="1"/>)"));
  EXPECT_THAT(refusal(path), AllOf(HasSubstr("geom 'rod'"), HasSubstr("box or a sphere")));
}

TEST(WorldErrors, UnsupportedObstacleType) {
  const std::string path = write_temp_world(
      mini_world(R"(<geom name="egg" type="ellipsoid" pos="5 5 0.5" size="0.5 0.4 0.3"/>)"));
  EXPECT_THAT(refusal(path),
              AllOf(HasSubstr("geom 'egg'"), HasSubstr("obstacle type not supported")));
}

TEST(WorldErrors, NavigationNeedsAGoal) {
  std::string xml = mini_world("");
  xml.erase(xml.find(R"(<site name="goal0")"),
            std::string(R"(<site name="goal0" type="sphere" pos="8 8 0.5" size="0.5"/>)").size());
  EXPECT_THAT(refusal(write_temp_world(xml)),
              AllOf(HasSubstr("site 'goal*'"), HasSubstr("missing")));
}

TEST(WorldErrors, DronetagNeedsDrones) {
  EXPECT_THAT(refusal(write_temp_world(mini_world("", "", "dronetag"))),
              HasSubstr("dronetag needs drones"));
}

// A goal the robot cannot reach is refused at load, naming the site (issue 18: a walled-in
// goal was accepted and one Maze2D episode then planned in vain for over 400 s).
struct UnreachableCase {
  const char* name;
  const char* body;
  const char* site;
  const char* problem;
};
class WorldUnreachable : public ::testing::TestWithParam<UnreachableCase> {};
TEST_P(WorldUnreachable, IsRefusedByName) {
  const UnreachableCase& c = GetParam();
  const std::string path = write_temp_world(mini_world(c.body), c.name);
  EXPECT_THAT(refusal(path), AllOf(HasSubstr(path), HasSubstr(c.site), HasSubstr(c.problem)));
}
INSTANTIATE_TEST_SUITE_P(
    Goals, WorldUnreachable,
    ::testing::Values(
        // The goal's corner (x, y > 6.5) closed off by two walls and the bounds.
        UnreachableCase{"walled_in_goal",
                        R"(<geom type="box" pos="8.25 6.5 0.5" size="1.75 0.2 0.5"/>
                           <geom type="box" pos="6.5 8.25 0.5" size="0.2 1.75 0.5"/>)",
                        "site 'spawn0'", "no goal is reachable"},
        UnreachableCase{"spawn_in_wall", R"(<geom type="box" pos="1 1 0.5" size="0.6 0.6 0.5"/>)",
                        "site 'spawn0'", "inside an obstacle"},
        UnreachableCase{"goal_in_block", R"(<geom type="box" pos="8 8 0.5" size="0.9 0.9 0.5"/>)",
                        "site 'goal0'", "inside an obstacle"}),
    [](const ::testing::TestParamInfo<UnreachableCase>& p) { return std::string(p.param.name); });

// A goal behind a wall the robot can go around loads (and committed_worlds_test loads every
// committed world through the same check).
TEST(WorldErrors, AReachableGoalBehindAWallLoads) {
  EXPECT_NO_THROW(World::load(
      write_temp_world(mini_world(R"(<geom type="box" pos="4 5 0.5" size="0.2 3 0.5"/>)"))));
}

}  // namespace
}  // namespace ropras3::sim::world
