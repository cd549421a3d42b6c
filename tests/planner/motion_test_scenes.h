// State samplers shared by the motion tests: states placed exactly on obstacle surfaces, edges
// and corners as well as at random. (Their scenes come from scene_builder.h.)
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "planner/random.h"
#include "planner/scene.h"

namespace ropras3::planner::motion::testing {

inline Eigen::Vector3d uniform_in(Rng& rng, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return {rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()), rng.uniform(lo.z(), hi.z())};
}

inline Eigen::Vector3d unit_vector(Rng& rng) {
  return Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
}

// A robot centre touching an obstacle exactly (face, edge or corner for boxes), slightly
// inside or outside it, or anywhere at random; 2-D robots keep their fixed height.
inline Eigen::Vector3d tricky_centre(Rng& rng, const Scene& s) {
  const Robot& r = s.robot;
  const Eigen::Vector3d ext =
      r.shape == RobotShape::Box ? r.half : Eigen::Vector3d::Constant(r.radius);
  Eigen::Vector3d c = uniform_in(rng, s.bounds.lo - Eigen::Vector3d::Constant(0.5),
                                 s.bounds.hi + Eigen::Vector3d::Constant(0.5));
  const double nudge[] = {0, 0, 0, 1e-12, -1e-12, 1e-7, -1e-7, 0.05};
  const double eps = nudge[rng.below(8)];
  const int pick = int(rng.below(10));
  if (pick < 2) {
    // On the bounds.
    const int axis = int(rng.below(3));
    c[axis] = rng.bernoulli(0.5) ? s.bounds.lo[axis] + ext[axis] + eps
                                 : s.bounds.hi[axis] - ext[axis] - eps;
  } else if (pick < 6 && !s.boxes.empty()) {
    const Box& b = s.boxes[rng.below(s.boxes.size())];
    // Each axis: on a face plane (touching) or somewhere across it.
    Eigen::Vector3d local;
    for (int a = 0; a < 3; ++a) {
      const double reach = b.half[a] + (b.axis_aligned ? ext[a] : 0.0) + eps;
      local[a] =
          rng.bernoulli(0.6) ? (rng.bernoulli(0.5) ? reach : -reach) : rng.uniform(-reach, reach);
    }
    c = b.center + b.rot * local;
  } else if (pick < 7 && !s.spheres.empty()) {
    const Sphere& sp = s.spheres[rng.below(s.spheres.size())];
    c = sp.center + (sp.radius + ext.minCoeff() + eps) * unit_vector(rng);
  } else if (pick < 8 && !s.capsules.empty()) {
    const Capsule& cap = s.capsules[rng.below(s.capsules.size())];
    c = cap.p0 + rng.uniform() * (cap.p1 - cap.p0) +
        (cap.radius + ext.minCoeff() + eps) * unit_vector(rng);
  } else if (pick < 9 && !s.cylinders.empty()) {
    const Cylinder& cyl = s.cylinders[rng.below(s.cylinders.size())];
    Eigen::Vector3d radial = unit_vector(rng);
    radial -= radial.dot(cyl.axis) * cyl.axis;
    if (radial.norm() > 1e-6) radial.normalize();
    c = cyl.center + rng.uniform(-1.2, 1.2) * cyl.half_length * cyl.axis +
        (cyl.radius + ext.minCoeff() + eps) * radial;
  }
  if (r.dims == 2) c.z() = r.fixed_z;
  return c;
}

}  // namespace ropras3::planner::motion::testing
