// Helpers for the world tests: committed world paths and throw-away MJCF files.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "sim/world/world_files.h"

namespace ropras3::sim::testing {

inline std::string world_path(const std::string& name) {
  return ropras3::sim::world::source_tree() + "/worlds/" + name + ".xml";
}

inline const std::vector<std::string>& committed_worlds() {
  static const std::vector<std::string> names = {"lightdark",  "maze2d",     "maze2d_corridors",
                                                 "random3d_1", "random3d_2", "random3d_3",
                                                 "random3d_4", "dronetag",   "dronetag_pillars"};
  return names;
}

// Writes `xml` to a file named after the running test in a fresh temporary folder.
inline std::string write_temp_world(const std::string& xml, const std::string& suffix = "") {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "ropras3_world_tests";
  std::filesystem::create_directories(dir);
  std::string name = std::string(info->test_suite_name()) + "." + info->name() + suffix + ".xml";
  for (char& c : name)
    if (c == '/') c = '_';  // parameterised tests are named Suite/Test/0
  const std::filesystem::path file = dir / name;
  std::ofstream(file) << xml;
  return file.string();
}

// A minimal valid 2-D world around `body` (geoms, sites) and `custom` (entries beyond scenario
// and bounds). The robot is inline, so the file works from any folder.
inline std::string mini_world(
    const std::string& body, const std::string& custom = "",
    const std::string& scenario = "navigation",
    const std::string& robot_geom = R"(<geom type="box" size="0.25 0.25 0.25" mass="1"/>)") {
  return R"(<mujoco>
  <custom>
    <text name="scenario" data=")" +
         scenario + R"("/>
    <numeric name="bounds" data="0 0 0 10 10 1"/>
    )" + custom +
         R"(
  </custom>
  <worldbody>
    <geom name="floor" type="plane" pos="5 5 0" size="5 5 0.1"/>
    <body name="robot" pos="0 0 0.5">
      <joint name="robot_x" type="slide" axis="1 0 0" damping="40"/>
      <joint name="robot_y" type="slide" axis="0 1 0" damping="40"/>
      )" +
         robot_geom + R"(
    </body>
    <site name="spawn0" type="sphere" pos="1 1 0.5" size="0.3"/>
    <site name="goal0" type="sphere" pos="8 8 0.5" size="0.5"/>
    )" + body +
         R"(
  </worldbody>
  <actuator>
    <position name="robot_x" joint="robot_x" kp="400"/>
    <position name="robot_y" joint="robot_y" kp="400"/>
  </actuator>
</mujoco>
)";
}

}  // namespace ropras3::sim::testing
