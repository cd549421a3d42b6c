#include "sim/world/extract_scene.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>
#include <string_view>

#include "sim/world/extract_scene_mesh.h"
#include "sim/world/world_error.h"

namespace ropras3::sim::world {
namespace {

std::string geom_name(const mjModel* m, int g) {
  const char* n = mj_id2name(m, mjOBJ_GEOM, g);
  return n ? std::string(n) : fmt::format("geom{}", g);
}

Eigen::Matrix3d rot_of(const mjtNum* xmat) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = xmat[3 * i + j];
  return r;
}

// A box rotated by a signed permutation is an axis-aligned box with permuted half-extents;
// the motion core's fast path handles those, so they are recognised here.
void snap_axis_aligned(planner::Box& b) {
  const Eigen::Matrix3d a = b.rot.cwiseAbs();
  const bool permutation = ((a.array() < 1e-9) || ((a.array() - 1).abs() < 1e-9)).all();
  if (!permutation) {
    b.axis_aligned = false;
    return;
  }
  b.half = (a * b.half).eval();
  b.rot.setIdentity();
  b.axis_aligned = true;
}

planner::Bounds read_bounds(const mjModel* m, const std::string& path) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, "bounds");
  if (id < 0)
    throw WorldError(fmt::format(
        "{}: custom numeric 'bounds': missing (data=\"xlo ylo zlo xhi yhi zhi\", the box the "
        "robot's body stays in)",
        path));
  if (m->numeric_size[id] != 6)
    throw WorldError(fmt::format("{}: custom numeric 'bounds': has {} values, expected 6", path,
                                 m->numeric_size[id]));
  const mjtNum* d = m->numeric_data + m->numeric_adr[id];
  planner::Bounds b;
  b.lo = Eigen::Vector3d(d[0], d[1], d[2]);
  b.hi = Eigen::Vector3d(d[3], d[4], d[5]);
  if (!(b.lo.array() <= b.hi.array()).all())
    throw WorldError(fmt::format("{}: custom numeric 'bounds': lo must not exceed hi", path));
  return b;
}

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

}  // namespace

planner::Scene extract_scene(const mjModel* m, const ExtractOptions& opt,
                             std::vector<int>* region_sites) {
  const std::string& path = opt.path;
  planner::Scene scene;
  scene.params = extract_params(m, path);
  scene.bounds = read_bounds(m, path);

  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  mj_forward(m, d.get());

  // The robot's shape, from the first robot's colliding geoms (all drones share it).
  planner::Robot& robot = scene.robot;
  robot.count = opt.robot_count;
  robot.dims = opt.robot_dims;
  robot.fixed_z = opt.robot_fixed_z;
  if (opt.robot_geoms.size() != 1)
    throw WorldError(
        fmt::format("{}: robot body: has {} colliding geoms, expected exactly 1 "
                    "(visual geoms need contype=\"0\" conaffinity=\"0\")",
                    path, opt.robot_geoms.size()));
  const int rg = opt.robot_geoms.front();
  const std::string rname = fmt::format("geom '{}'", geom_name(m, rg));
  const mjtNum* rsize = m->geom_size + 3 * rg;
  const Eigen::Vector3d roff(m->geom_pos[3 * rg], m->geom_pos[3 * rg + 1], m->geom_pos[3 * rg + 2]);
  const mjtNum* rq = m->geom_quat + 4 * rg;
  if (roff.norm() > 1e-12 || rq[0] != 1)
    throw WorldError(fmt::format(
        "{}: {}: the robot's collision geom must sit unrotated at its body's origin", path, rname));
  if (m->geom_type[rg] == mjGEOM_BOX) {
    robot.shape = planner::RobotShape::Box;
    robot.half = Eigen::Vector3d(rsize[0], rsize[1], rsize[2]);
  } else if (m->geom_type[rg] == mjGEOM_SPHERE) {
    robot.shape = planner::RobotShape::Sphere;
    robot.radius = rsize[0];
    robot.half = Eigen::Vector3d::Constant(rsize[0]);
  } else {
    throw WorldError(
        fmt::format("{}: {}: the robot's collision geom must be a box or a sphere", path, rname));
  }

  // Obstacles.
  const double slab = 2 * (scene.bounds.hi - scene.bounds.lo).maxCoeff() + 10;
  MeshIndex meshes(path);
  for (int g = 0; g < m->ngeom; ++g) {
    if (!m->geom_contype[g] && !m->geom_conaffinity[g]) continue;
    if (std::find(opt.excluded_bodies.begin(), opt.excluded_bodies.end(), m->geom_bodyid[g]) !=
        opt.excluded_bodies.end())
      continue;
    const std::string name = geom_name(m, g);
    const Eigen::Vector3d pos(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1],
                              d->geom_xpos[3 * g + 2]);
    const Eigen::Matrix3d rot = rot_of(d->geom_xmat + 9 * g);
    const mjtNum* size = m->geom_size + 3 * g;
    switch (m->geom_type[g]) {
      case mjGEOM_BOX: {
        planner::Box b{pos, Eigen::Vector3d(size[0], size[1], size[2]), rot, false, name};
        snap_axis_aligned(b);
        scene.boxes.push_back(b);
        break;
      }
      case mjGEOM_PLANE: {  // the solid half-space behind the plane, as a thick slab
        planner::Box b{pos - rot.col(2) * slab, Eigen::Vector3d::Constant(slab), rot, false, name};
        snap_axis_aligned(b);
        scene.boxes.push_back(b);
        break;
      }
      case mjGEOM_SPHERE:
        scene.spheres.push_back({pos, size[0], name});
        break;
      case mjGEOM_CAPSULE:
        scene.capsules.push_back(
            {pos - rot.col(2) * size[1], pos + rot.col(2) * size[1], size[0], name});
        break;
      case mjGEOM_CYLINDER:
        scene.cylinders.push_back({pos, rot.col(2), size[1], size[0], name});
        break;
      case mjGEOM_MESH: {
        const planner::Box local = meshes.bound(m, m->geom_dataid[g], name);
        planner::Box b{pos + rot * local.center, local.half, rot * local.rot, false, name};
        snap_axis_aligned(b);
        scene.boxes.push_back(b);
        break;
      }
      default:
        throw WorldError(fmt::format(
            "{}: geom '{}': obstacle type not supported (use box, sphere, capsule, cylinder, "
            "plane or mesh)",
            path, name));
    }
  }

  // Regions.
  static constexpr std::pair<const char*, planner::RegionKind> kPrefixes[] = {
      {"landmark", planner::RegionKind::Landmark},
      {"danger", planner::RegionKind::Danger},
      {"goal", planner::RegionKind::Goal},
      {"spawn", planner::RegionKind::Spawn},
      {"light", planner::RegionKind::Light}};
  for (int s = 0; s < m->nsite; ++s) {
    const char* raw = mj_id2name(m, mjOBJ_SITE, s);
    if (!raw) continue;
    const std::string name = raw;
    for (const auto& [prefix, kind] : kPrefixes) {
      if (!starts_with(name, prefix)) continue;
      planner::Region r;
      r.kind = kind;
      r.name = name;
      r.center =
          Eigen::Vector3d(d->site_xpos[3 * s], d->site_xpos[3 * s + 1], d->site_xpos[3 * s + 2]);
      r.rot = rot_of(d->site_xmat + 9 * s);
      const mjtNum* size = m->site_size + 3 * s;
      switch (m->site_type[s]) {
        case mjGEOM_BOX:
          r.shape = planner::RegionShape::Box;
          r.half = Eigen::Vector3d(size[0], size[1], size[2]);
          break;
        case mjGEOM_SPHERE:
          r.shape = planner::RegionShape::Sphere;
          r.half = Eigen::Vector3d(size[0], 0, 0);
          break;
        case mjGEOM_CYLINDER:
          r.shape = planner::RegionShape::Cylinder;
          r.half = Eigen::Vector3d(size[0], 0, size[1]);
          break;
        default:
          throw WorldError(fmt::format(
              "{}: site '{}': region shape not supported (use type box, sphere or cylinder)", path,
              name));
      }
      if (robot.dims == 2 &&
          !r.contains(Eigen::Vector3d(r.center.x(), r.center.y(), robot.fixed_z)))
        throw WorldError(
            fmt::format("{}: site '{}': a 2-D world's region must span the robot's height z = {}",
                        path, name, robot.fixed_z));
      scene.regions.push_back(r);
      if (region_sites) region_sites->push_back(s);
      break;
    }
  }
  return scene;
}

}  // namespace ropras3::sim::world
