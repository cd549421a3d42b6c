// World generation: the seeded Random3D generator and the procedural model meshes.
//
// Random3D worlds and the models' meshes are generated, not hand-written, so that they can be
// regenerated from one command (`ropras3 world gen …`) and their properties (path length,
// clearance, watertight meshes) hold by construction and are checked before writing.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "planner/scene.h"

namespace ropras3::sim::worldgen {

// A triangle mesh in its own frame (metres); triangles are counter-clockwise seen from outside.
struct TriMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;

  // Append a closed box of half-extents `half`, rotated by `rot` about its centre `center`.
  void add_box(const Eigen::Vector3f& center, const Eigen::Vector3f& half,
               const Eigen::Matrix3f& rot = Eigen::Matrix3f::Identity());
  // Append a closed cylinder along z of `radius` and half-height `half_height`, `segments` sides.
  void add_cylinder(const Eigen::Vector3f& center, float radius, float half_height, int segments);
  // Signed volume (positive when every part is closed and oriented outwards).
  double volume() const;
};

// The drone's visual mesh: a quadrotor (body, four arms, motors, rotor discs and skids), centred
// at the origin and symmetric, about 0.5 m across, so MuJoCo places it without an offset.
TriMesh drone_mesh();
// A pillar crate: a square prism 0.8 x 0.8 x 4 m, deliberately authored off-centre and rotated
// in its file frame, so that the extractor's mesh registration is exercised by a real world.
TriMesh pillar_mesh();

// Write `mesh` as binary STL (the mesh format MuJoCo 2.2.2 reads) through assimp's exporter.
// Throws std::runtime_error naming the file if assimp cannot write it.
void write_stl(const TriMesh& mesh, const std::filesystem::path& file);

// Parameters of one Random3D variant (SCENARIOS.md: #1 100/15, #2 200/10, #3 300/10, #4 400/5).
struct Random3dSpec {
  int obstacles = 100;
  int dangers = 15;
  int landmarks = 24;
  std::uint64_t seed = 1;
  double min_goal_moves = 40;  // the goal's shortest free path from the centre spawn, in moves
  std::string name = "random3d";
};

// Generate a Random3D world as MJCF text. `models_dir` is the path from the written file's
// folder to models/ (MuJoCo 2.2.2 resolves <include> relative to the main file only). Obstacles
// fill whole lattice cells, so every lattice point is either deep inside an obstacle or 0.25 m
// clear of one; the goal is drawn until its shortest danger-free path from the spawn is at least
// spec.min_goal_moves moves. Throws std::invalid_argument on impossible specs (negative
// counts, too many obstacles) or when no goal can be placed after many tries.
std::string generate_random3d(const Random3dSpec& spec, const std::string& models_dir);

}  // namespace ropras3::sim::worldgen
