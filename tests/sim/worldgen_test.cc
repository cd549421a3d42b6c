// The Random3D generator is deterministic in its seed and honours its spec; the written world
// loads and its goal is where the generator says.
#include "sim/worldgen/worldgen.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim/world/world.h"
#include "sim/world/world_files.h"

namespace ropras3::sim::worldgen {
namespace {

TEST(Random3dGenerator, SameSeedSameWorldOtherSeedOtherWorld) {
  Random3dSpec spec;
  spec.obstacles = 50;
  spec.dangers = 4;
  spec.seed = 7;
  const std::string a = generate_random3d(spec, "../models");
  EXPECT_EQ(a, generate_random3d(spec, "../models"));
  spec.seed = 8;
  EXPECT_NE(a, generate_random3d(spec, "../models"));
}

TEST(Random3dGenerator, WrittenWorldLoadsWithTheRequestedCounts) {
  Random3dSpec spec;
  spec.obstacles = 120;
  spec.dangers = 6;
  spec.landmarks = 9;
  spec.seed = 3;
  // Written beside the repository's models so the relative include resolves.
  const auto file = std::filesystem::temp_directory_path() / "ropras3_random3d_gen_test.xml";
  const auto rel = std::filesystem::relative(
      std::filesystem::path(ropras3::sim::world::source_tree()) / "models", file.parent_path());
  std::ofstream(file) << generate_random3d(spec, rel.string());
  const world::World w = world::World::load(file.string());
  EXPECT_EQ(w.scene().obstacle_count(), 125u);  // + floor and four walls
  EXPECT_EQ(w.scene().regions_of(planner::RegionKind::Danger).size(), 6u);
  EXPECT_EQ(w.scene().regions_of(planner::RegionKind::Landmark).size(), 9u);
  EXPECT_GE(w.params().extra.at("goal_path_moves"), 40);
}

TEST(Random3dGenerator, RefusesImpossibleSpecs) {
  Random3dSpec spec;
  spec.obstacles = -1;
  EXPECT_THROW(generate_random3d(spec, "../models"), std::invalid_argument);
  spec.obstacles = 10;
  spec.min_goal_moves = 500;  // farther than any cell of the map
  EXPECT_THAT([&] { generate_random3d(spec, "../models"); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("500 moves")));
}

}  // namespace
}  // namespace ropras3::sim::worldgen
