#include "sim/world/extract_scene_mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>
#include <tinyxml2.h>

#include <Eigen/Dense>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <sstream>

#include "sim/world/world_error.h"

namespace ropras3::sim::world {
namespace fs = std::filesystem;

planner::Box tightest_face_box(const std::vector<Eigen::Vector3d>& points,
                               const std::vector<Eigen::Vector3i>& triangles) {
  planner::Box best;
  double best_volume = INFINITY;
  auto consider = [&](const Eigen::Matrix3d& axes) {  // columns: the box's axes
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
    for (const Eigen::Vector3d& p : points) {
      const Eigen::Vector3d q = axes.transpose() * p;
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    const Eigen::Vector3d half = (hi - lo) / 2;
    const double volume = half.prod();
    if (volume < best_volume - 1e-12) {
      best_volume = volume;
      best.center = axes * ((hi + lo) / 2);
      best.half = half;
      best.rot = axes;
    }
  };
  consider(Eigen::Matrix3d::Identity());
  // Only the largest faces' frames are tried on big meshes: keeps the cost O(512 · vertices).
  std::vector<std::pair<double, Eigen::Vector3i>> faces;
  for (const Eigen::Vector3i& t : triangles) {
    const double area = (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]).norm();
    if (area > 1e-12) faces.emplace_back(area, t);
  }
  if (faces.size() > 512) {
    std::nth_element(faces.begin(), faces.begin() + 512, faces.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    faces.resize(512);
  }
  for (const auto& [area, t] : faces) {
    const Eigen::Vector3d n =
        (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]).normalized();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e = points[t[(k + 1) % 3]] - points[t[k]];
      if (e.norm() < 1e-12) continue;
      Eigen::Matrix3d axes;
      axes.col(0) = e.normalized();
      axes.col(1) = n.cross(axes.col(0));
      axes.col(2) = n;
      consider(axes);
    }
  }
  best.axis_aligned = best.rot.isIdentity(1e-12);
  return best;
}

void MeshIndex::parse_file(const fs::path& file, int depth) {
  if (depth > 8) throw WorldError(fmt::format("{}: <include>: nested too deeply", world_path_));
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(file.string().c_str()) != tinyxml2::XML_SUCCESS)
    throw WorldError(
        fmt::format("{}: {}: cannot parse XML: {}", world_path_, file.string(), doc.ErrorStr()));
  const tinyxml2::XMLElement* root = doc.RootElement();
  const fs::path main_dir = fs::path(world_path_).parent_path();
  for (const tinyxml2::XMLElement* e = root ? root->FirstChildElement() : nullptr; e;
       e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag == "compiler") {
      // MuJoCo resolves meshdir (else assetdir) against the main file's folder.
      if (const char* dir = e->Attribute("meshdir"))
        meshdir_ = main_dir / dir;
      else if (const char* adir = e->Attribute("assetdir"))
        meshdir_ = main_dir / adir;
    } else if (tag == "include") {
      if (const char* inc = e->Attribute("file")) parse_file(main_dir / inc, depth + 1);
    } else if (tag == "asset") {
      for (const tinyxml2::XMLElement* a = e->FirstChildElement("mesh"); a;
           a = a->NextSiblingElement("mesh")) {
        const char* f = a->Attribute("file");
        if (!f) continue;
        Entry entry;
        entry.file = f;
        if (const char* s = a->Attribute("scale")) {
          std::istringstream in(s);
          in >> entry.scale.x() >> entry.scale.y() >> entry.scale.z();
        }
        const char* n = a->Attribute("name");
        entries_[n ? std::string(n) : fs::path(f).stem().string()] = entry;
      }
    }
  }
}

void MeshIndex::parse() {
  if (parsed_) return;
  meshdir_ = fs::path(world_path_).parent_path();
  parse_file(world_path_, 0);
  parsed_ = true;
}

planner::Box MeshIndex::bound(const mjModel* m, int mesh_id, const std::string& geom) {
  parse();
  const char* raw = mj_id2name(m, mjOBJ_MESH, mesh_id);
  const std::string mesh = raw ? raw : "";
  const std::string where = fmt::format("{}: geom '{}' (mesh '{}')", world_path_, geom, mesh);
  const auto it = entries_.find(mesh);
  if (it == entries_.end())
    throw WorldError(
        fmt::format("{}: no <mesh file> of that name in the world or its includes", where));
  const fs::path file =
      it->second.file.is_absolute() ? it->second.file : meshdir_ / it->second.file;

  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (!scene || scene->mNumMeshes == 0)
    throw WorldError(fmt::format("{}: assimp cannot read {}: {}", where, file.string(),
                                 importer.GetErrorString()));
  std::vector<Eigen::Vector3d> pts;
  std::vector<Eigen::Vector3i> tris;
  for (unsigned k = 0; k < scene->mNumMeshes; ++k) {
    const aiMesh* am = scene->mMeshes[k];
    const int base = int(pts.size());
    for (unsigned v = 0; v < am->mNumVertices; ++v)
      pts.emplace_back(Eigen::Vector3d(am->mVertices[v].x, am->mVertices[v].y, am->mVertices[v].z)
                           .cwiseProduct(it->second.scale));
    for (unsigned f = 0; f < am->mNumFaces; ++f)
      if (am->mFaces[f].mNumIndices == 3)
        tris.emplace_back(base + int(am->mFaces[f].mIndices[0]),
                          base + int(am->mFaces[f].mIndices[1]),
                          base + int(am->mFaces[f].mIndices[2]));
  }
  const planner::Box from_file = tightest_face_box(pts, tris);

  // The same bound from MuJoCo's compiled copy, which lives in the geom's frame.
  std::vector<Eigen::Vector3d> mpts;
  std::vector<Eigen::Vector3i> mtris;
  const int vadr = m->mesh_vertadr[mesh_id], fadr = m->mesh_faceadr[mesh_id];
  for (int v = 0; v < m->mesh_vertnum[mesh_id]; ++v) {
    const float* p = m->mesh_vert + 3 * (vadr + v);
    mpts.emplace_back(p[0], p[1], p[2]);
  }
  for (int f = 0; f < m->mesh_facenum[mesh_id]; ++f) {
    const int* t = m->mesh_face + 3 * (fadr + f);
    mtris.emplace_back(t[0], t[1], t[2]);
  }
  const planner::Box in_geom = tightest_face_box(mpts, mtris);

  // Both are the least-volume face box of one solid, so their extents agree up to order.
  Eigen::Vector3d a = from_file.half, b = in_geom.half;
  std::sort(a.data(), a.data() + 3);
  std::sort(b.data(), b.data() + 3);
  const double tol = 1e-4 * std::max(1.0, b.maxCoeff());
  if ((a - b).cwiseAbs().maxCoeff() > tol)
    throw WorldError(fmt::format(
        "{}: {} as read by assimp (half-extents {:.4f} {:.4f} {:.4f}) differs from MuJoCo's "
        "compiled mesh ({:.4f} {:.4f} {:.4f})",
        where, file.string(), a.x(), a.y(), a.z(), b.x(), b.y(), b.z()));
  planner::Box out = in_geom;
  out.name = geom;
  return out;
}

}  // namespace ropras3::sim::world
