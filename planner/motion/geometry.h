// Exact scalar overlap tests between the robot's shapes (an axis-aligned box or a sphere) and
// the obstacle shapes of planner::Scene. They are the reference the SIMD checker is tested
// against, so each is written for exactness first: touching always counts as overlapping.
#pragma once

#include <Eigen/Core>

#include "planner/scene.h"

namespace ropras3::planner::motion {

// Squared distance from point p to the axis-aligned box |x - c| <= h (0 inside).
double sq_dist_point_aabb(const Eigen::Vector3d& p, const Eigen::Vector3d& c,
                          const Eigen::Vector3d& h);
// Squared distance from point p to the segment a–b (a == b allowed).
double sq_dist_point_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b);
// Squared distance from the segment a–b to the axis-aligned box |x - c| <= h.
double sq_dist_segment_aabb(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& c, const Eigen::Vector3d& h);
// Squared distance from point p to a solid cylinder.
double sq_dist_point_cylinder(const Eigen::Vector3d& p, const Cylinder& cyl);

// An axis-aligned box (centre c, half-extents h) against each obstacle shape.
bool aabb_overlaps(const Eigen::Vector3d& c, const Eigen::Vector3d& h, const Box& box);
bool aabb_overlaps(const Eigen::Vector3d& c, const Eigen::Vector3d& h, const Sphere& s);
bool aabb_overlaps(const Eigen::Vector3d& c, const Eigen::Vector3d& h, const Capsule& cap);
bool aabb_overlaps(const Eigen::Vector3d& c, const Eigen::Vector3d& h, const Cylinder& cyl);

// A sphere (centre c, radius r) against each obstacle shape.
bool sphere_overlaps(const Eigen::Vector3d& c, double r, const Box& box);
bool sphere_overlaps(const Eigen::Vector3d& c, double r, const Sphere& s);
bool sphere_overlaps(const Eigen::Vector3d& c, double r, const Capsule& cap);
bool sphere_overlaps(const Eigen::Vector3d& c, double r, const Cylinder& cyl);

// The general box-against-cylinder test (GJK), exposed so tests can compare it with the
// closed form on aligned cylinders. Exact up to rounding; touching counts as overlapping.
bool aabb_overlaps_cylinder_gjk(const Eigen::Vector3d& c, const Eigen::Vector3d& h,
                                const Cylinder& cyl);

// The axis k (0, 1, 2) a cylinder's axis lies along, or -1 when it is tilted. Aligned
// cylinders (MuJoCo pillars) have a closed-form test; tilted ones against boxes use GJK.
int cylinder_aligned_axis(const Cylinder& cyl);

}  // namespace ropras3::planner::motion
