// Mesh obstacles for the scene extractor: where a world's mesh files are, and their bounds.
//
// MuJoCo 2.2.2 keeps no file names in mjModel, so the index reads the MJCF (and its
// <include>s) for <compiler meshdir/assetdir> and <mesh file scale>. MuJoCo recentres a mesh
// on its centroid and principal axes (the geom frame), so the bound is placed from MuJoCo's
// compiled vertices, and the file as assimp reads it must give the same box (extents within
// 1e-4 relative) or the world is refused: planner and physics then see one solid.
#pragma once

#include <mujoco/mujoco.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "planner/scene.h"

namespace ropras3::sim::world {

// A mesh obstacle's bound: the oriented box, in the mesh's file frame, of least volume among
// those aligned with a face and one of its edges (exact for boxes and prisms' hulls).
planner::Box tightest_face_box(const std::vector<Eigen::Vector3d>& points,
                               const std::vector<Eigen::Vector3i>& triangles);

class MeshIndex {
 public:
  explicit MeshIndex(std::string world_path) : world_path_(std::move(world_path)) {}

  // The oriented box bounding mesh `mesh_id` in the frame of a geom using it (MuJoCo's geom
  // frame). Throws WorldError naming the world, the geom and the mesh file on any problem.
  planner::Box bound(const mjModel* m, int mesh_id, const std::string& geom);

 private:
  struct Entry {
    std::filesystem::path file;
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  };
  void parse();
  void parse_file(const std::filesystem::path& file, int depth);

  std::string world_path_;
  bool parsed_ = false;
  std::filesystem::path meshdir_;
  std::map<std::string, Entry> entries_;  // by mesh name
};

}  // namespace ropras3::sim::world
