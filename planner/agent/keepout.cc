#include "planner/agent/keepout.h"

#include "planner/pomdp/rules.h"

namespace ropras3::planner::agent {

Scene keepout_scene(const Scene& scene, double margin) {
  if (margin < 0) margin = scene.params.step_size;
  Scene out = scene;
  const bool planar = scene.robot.dims == 2;
  const double z_mid = 0.5 * (scene.bounds.lo.z() + scene.bounds.hi.z());
  const double z_half = 0.5 * (scene.bounds.hi.z() - scene.bounds.lo.z()) + 1.0;
  for (const Region* r : scene.regions_of(RegionKind::Danger)) {
    switch (r->shape) {
      case RegionShape::Box: {
        Box b;
        b.center = r->center;
        b.half = r->half.array() + margin;
        b.rot = r->rot;
        b.axis_aligned = r->rot.isIdentity(1e-12);
        if (planar) {
          b.center.z() = z_mid;
          b.half.z() = z_half;
        }
        b.name = "keepout:" + r->name;
        out.boxes.push_back(b);
        break;
      }
      case RegionShape::Sphere: {
        if (planar) {
          Cylinder c;
          c.center = {r->center.x(), r->center.y(), z_mid};
          c.radius = r->half.x() + margin;
          c.half_length = z_half;
          c.name = "keepout:" + r->name;
          out.cylinders.push_back(c);
        } else {
          Sphere s;
          s.center = r->center;
          s.radius = r->half.x() + margin;
          s.name = "keepout:" + r->name;
          out.spheres.push_back(s);
        }
        break;
      }
      case RegionShape::Cylinder: {
        Cylinder c;
        c.center = r->center;
        c.axis = r->rot.col(2);
        c.radius = r->half.x() + margin;
        c.half_length = r->half.z() + margin;
        if (planar) {
          c.center.z() = z_mid;
          c.axis = Eigen::Vector3d::UnitZ();
          c.half_length = z_half;
        }
        c.name = "keepout:" + r->name;
        out.cylinders.push_back(c);
        break;
      }
    }
  }
  return out;
}

pomdp::FreeSpace keepout_free_space(const Scene& scene, pomdp::FreeSpace free, double margin) {
  if (margin < 0) margin = scene.params.step_size;
  const auto dangers = scene.regions_of(RegionKind::Danger);
  if (dangers.empty()) return free;
  // The regions are copied: the FreeSpace must not refer into a scene that may go away.
  std::vector<Region> copies;
  for (const Region* r : dangers) copies.push_back(*r);
  const bool planar = scene.robot.dims == 2;
  auto in_danger = [copies, planar, margin](const Eigen::Vector3d& p) {
    for (const Region& r : copies)
      if (pomdp::rules::distance_to(r, p, planar) <= margin) return true;
    return false;
  };
  pomdp::FreeSpace out;
  out.valid = [valid = free.valid, in_danger](const Eigen::Vector3d& q) {
    return valid(q) && !in_danger(q);
  };
  out.step_valid = [step = free.step_valid, in_danger](const Eigen::Vector3d& a,
                                                       const Eigen::Vector3d& b) {
    return step(a, b) && !in_danger(b) && !in_danger(a);
  };
  return out;
}

}  // namespace ropras3::planner::agent
