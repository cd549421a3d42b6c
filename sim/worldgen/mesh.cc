// Procedural model meshes (drone, pillar crate) and their STL export through assimp.
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <assimp/Exporter.hpp>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "sim/worldgen/worldgen.h"

namespace ropras3::sim::worldgen {

void TriMesh::add_box(const Eigen::Vector3f& center, const Eigen::Vector3f& half,
                      const Eigen::Matrix3f& rot) {
  const int base = int(vertices.size());
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3f corner((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                                 (i & 4) ? half.z() : -half.z());
    vertices.push_back(center + rot * corner);
  }
  // Two triangles per face (corner bits: 0 x, 1 y, 2 z), then each is turned to face outwards.
  static constexpr int kFaces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                       {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& f : kFaces) {
    for (const Eigen::Vector3i& t : {Eigen::Vector3i(base + f[0], base + f[1], base + f[2]),
                                     Eigen::Vector3i(base + f[0], base + f[2], base + f[3])}) {
      const Eigen::Vector3f &a = vertices[t[0]], &b = vertices[t[1]], &c = vertices[t[2]];
      const bool outwards = (b - a).cross(c - a).dot((a + b + c) / 3.0f - center) > 0;
      triangles.push_back(outwards ? t : Eigen::Vector3i(t[0], t[2], t[1]));
    }
  }
}

void TriMesh::add_cylinder(const Eigen::Vector3f& center, float radius, float half_height,
                           int segments) {
  const int base = int(vertices.size());
  vertices.push_back(center + Eigen::Vector3f(0, 0, -half_height));  // bottom cap centre
  vertices.push_back(center + Eigen::Vector3f(0, 0, half_height));   // top cap centre
  for (int i = 0; i < segments; ++i) {
    const float a = 2.0f * float(M_PI) * float(i) / float(segments);
    const Eigen::Vector3f rim(radius * std::cos(a), radius * std::sin(a), 0);
    vertices.push_back(center + rim + Eigen::Vector3f(0, 0, -half_height));
    vertices.push_back(center + rim + Eigen::Vector3f(0, 0, half_height));
  }
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    const int b0 = base + 2 + 2 * i, t0 = b0 + 1, b1 = base + 2 + 2 * j, t1 = b1 + 1;
    triangles.emplace_back(base, b1, b0);      // bottom cap, facing -z
    triangles.emplace_back(base + 1, t0, t1);  // top cap, facing +z
    triangles.emplace_back(b0, b1, t1);        // side
    triangles.emplace_back(b0, t1, t0);
  }
}

double TriMesh::volume() const {
  double v = 0;
  for (const Eigen::Vector3i& t : triangles)
    v += vertices[t[0]].cast<double>().dot(
             vertices[t[1]].cast<double>().cross(vertices[t[2]].cast<double>())) /
         6.0;
  return v;
}

TriMesh drone_mesh() {
  TriMesh m;
  m.add_box({0, 0, 0}, {0.07f, 0.05f, 0.025f});             // fuselage
  m.add_box({0.075f, 0, -0.005f}, {0.01f, 0.03f, 0.012f});  // camera pod at the front (+x)
  const float arm = 0.17f;  // motor distance from the centre, on the diagonals
  for (int k = 0; k < 4; ++k) {
    const float a = float(M_PI) / 4.0f + float(k) * float(M_PI) / 2.0f;
    const Eigen::Matrix3f rot = Eigen::AngleAxisf(a, Eigen::Vector3f::UnitZ()).toRotationMatrix();
    const Eigen::Vector3f dir(std::cos(a), std::sin(a), 0);
    m.add_box(dir * (arm / 2), {arm / 2, 0.008f, 0.006f}, rot);                     // arm
    m.add_cylinder(dir * arm + Eigen::Vector3f(0, 0, 0.012f), 0.018f, 0.018f, 16);  // motor
    m.add_cylinder(dir * arm + Eigen::Vector3f(0, 0, 0.034f), 0.075f, 0.003f, 32);  // rotor disc
  }
  for (float side : {-1.0f, 1.0f}) {  // landing skids
    m.add_box({0, side * 0.045f, -0.04f}, {0.003f, 0.003f, 0.015f});
    m.add_box({0, side * 0.045f, -0.055f}, {0.08f, 0.005f, 0.003f});
  }
  return m;
}

TriMesh pillar_mesh() {
  TriMesh m;
  const Eigen::Matrix3f rot =
      Eigen::AngleAxisf(float(M_PI) / 6.0f, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  m.add_box({0.3f, -0.2f, 2.0f}, {0.4f, 0.4f, 2.0f}, rot);
  return m;
}

void write_stl(const TriMesh& mesh, const std::filesystem::path& file) {
  // aiScene's destructor frees what it points to, so everything is allocated with new[].
  auto scene = std::make_unique<aiScene>();
  scene->mRootNode = new aiNode();
  scene->mRootNode->mMeshes = new unsigned[1]{0};
  scene->mRootNode->mNumMeshes = 1;
  scene->mMaterials = new aiMaterial* [1] { new aiMaterial() };
  scene->mNumMaterials = 1;
  auto* m = new aiMesh();
  scene->mMeshes = new aiMesh* [1] { m };
  scene->mNumMeshes = 1;
  m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  m->mMaterialIndex = 0;
  m->mNumVertices = unsigned(mesh.vertices.size());
  m->mVertices = new aiVector3D[m->mNumVertices];
  for (unsigned i = 0; i < m->mNumVertices; ++i) {
    const Eigen::Vector3f& v = mesh.vertices[i];
    m->mVertices[i] = aiVector3D(v.x(), v.y(), v.z());
  }
  m->mNumFaces = unsigned(mesh.triangles.size());
  m->mFaces = new aiFace[m->mNumFaces];
  for (unsigned f = 0; f < m->mNumFaces; ++f) {
    m->mFaces[f].mNumIndices = 3;
    m->mFaces[f].mIndices = new unsigned[3];
    for (int k = 0; k < 3; ++k) m->mFaces[f].mIndices[k] = unsigned(mesh.triangles[f][k]);
  }
  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), "stlb", file.string()) != aiReturn_SUCCESS)
    throw std::runtime_error(file.string() +
                             ": assimp could not write STL: " + exporter.GetErrorString());
}

}  // namespace ropras3::sim::worldgen
