#include "planner/motion/geometry.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "planner/motion/kernels.h"

namespace ropras3::planner::motion {
namespace {

using Eigen::Vector3d;

// SAT slack for near-parallel edge pairs: without it a cross product of rounding-noise length
// could report a separation that does not exist. It errs towards "overlapping".
constexpr double kSatSlack = 1e-12;

// Support points (the farthest point along d) of the convex shapes GJK needs.
Vector3d support_aabb(const Vector3d& c, const Vector3d& h, const Vector3d& d) {
  return {c.x() + (d.x() >= 0 ? h.x() : -h.x()), c.y() + (d.y() >= 0 ? h.y() : -h.y()),
          c.z() + (d.z() >= 0 ? h.z() : -h.z())};
}

Vector3d support_cylinder(const Cylinder& cyl, const Vector3d& d) {
  const double along = d.dot(cyl.axis);
  Vector3d p = cyl.center + (along >= 0 ? cyl.half_length : -cyl.half_length) * cyl.axis;
  const Vector3d radial = d - along * cyl.axis;
  const double n = radial.norm();
  if (n > 0) p += (cyl.radius / n) * radial;
  return p;
}

// Boolean GJK on the Minkowski difference box - cylinder: true when the origin lies in it
// (the shapes overlap or touch). Each step either finds a plane with the whole difference
// strictly on the far side (separated) or shrinks the simplex towards the origin; an origin
// on a simplex feature, or no verdict within the cap, counts as touching.
class Gjk {
 public:
  Gjk(const Vector3d& c, const Vector3d& h, const Cylinder& cyl) : c_(c), h_(h), cyl_(cyl) {}

  bool overlap() {
    Vector3d d = c_ - cyl_.center;
    if (d.squaredNorm() == 0) d = Vector3d::UnitX();
    pts_[0] = support(d);
    n_ = 1;
    d = -pts_[0];
    for (int iter = 0; iter < 64; ++iter) {
      if (d.squaredNorm() == 0) return true;
      const Vector3d a = support(d);
      if (a.dot(d) < 0) return false;
      pts_[n_++] = a;
      if (reduce(d)) return true;
    }
    return true;
  }

 private:
  Vector3d support(const Vector3d& d) const {
    return support_aabb(c_, h_, d) - support_cylinder(cyl_, -d);
  }

  // Keeps the simplex feature nearest the origin (pts_[n_-1] is the newest point) and sets
  // the next search direction; true when the origin is enclosed.
  bool reduce(Vector3d& d) {
    switch (n_) {
      case 2:
        return line(pts_[1], pts_[0], d);
      case 3:
        return triangle(pts_[2], pts_[1], pts_[0], d);
      default:
        return tetrahedron(d);
    }
  }

  // Points by value: the callers pass elements of pts_, which these overwrite.
  bool line(Vector3d a, Vector3d b, Vector3d& d) {
    const Vector3d ab = b - a, ao = -a;
    if (ab.dot(ao) > 0) {
      pts_[0] = b;
      pts_[1] = a;
      n_ = 2;
      d = ab.cross(ao).cross(ab);
      // The origin on the segment's line, within it: touching.
      return d.squaredNorm() == 0;
    }
    pts_[0] = a;
    n_ = 1;
    d = ao;
    return false;
  }

  bool triangle(Vector3d a, Vector3d b, Vector3d c, Vector3d& d) {
    const Vector3d ab = b - a, ac = c - a, ao = -a;
    const Vector3d abc = ab.cross(ac);
    if (abc.cross(ac).dot(ao) > 0) {
      if (ac.dot(ao) > 0) {
        pts_[0] = c;
        pts_[1] = a;
        n_ = 2;
        d = ac.cross(ao).cross(ac);
        return d.squaredNorm() == 0;
      }
      return line(a, b, d);
    }
    if (ab.cross(abc).dot(ao) > 0) return line(a, b, d);
    const double side = abc.dot(ao);
    if (side == 0) return true;  // the origin lies in the triangle
    pts_[0] = side > 0 ? c : b;
    pts_[1] = side > 0 ? b : c;
    pts_[2] = a;
    n_ = 3;
    d = side > 0 ? abc : Vector3d(-abc);
    return false;
  }

  bool tetrahedron(Vector3d& d) {
    const Vector3d a = pts_[3], b = pts_[2], c = pts_[1], e = pts_[0];
    const Vector3d ao = -a;
    // Each face through a, its normal turned away from the fourth vertex.
    const std::array<std::array<Vector3d, 3>, 3> faces = {{{b, c, e}, {c, e, b}, {e, b, c}}};
    for (const auto& f : faces) {
      Vector3d n = (f[0] - a).cross(f[1] - a);
      if (n.dot(f[2] - a) > 0) n = -n;
      if (n.dot(ao) > 0) {
        return triangle(a, f[0], f[1], d);
      }
    }
    return true;
  }

  Vector3d c_, h_;
  const Cylinder& cyl_;
  std::array<Vector3d, 4> pts_;
  int n_ = 0;
};

// A cheap exact pre-test for the costly shapes: the box c +- h is clear of [lo, hi] by more
// than rounding could explain, so it cannot touch anything inside that bounding box.
bool clear_of_bounding_box(const Vector3d& c, const Vector3d& h, const Vector3d& lo,
                           const Vector3d& hi) {
  for (int i = 0; i < 3; ++i)
    if (c[i] + h[i] < lo[i] - 1e-9 || c[i] - h[i] > hi[i] + 1e-9) return true;
  return false;
}

}  // namespace

double sq_dist_point_aabb(const Vector3d& p, const Vector3d& c, const Vector3d& h) {
  return kernel::sq_excess(p.x() - c.x(), p.y() - c.y(), p.z() - c.z(), h);
}

double sq_dist_point_segment(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  return kernel::sq_dist_point_segment(kernel::P3<double>{p.x(), p.y(), p.z()}, a, b);
}

double sq_dist_segment_aabb(const Vector3d& a, const Vector3d& b, const Vector3d& c,
                            const Vector3d& h) {
  return kernel::sq_dist_segment_aabb(a, b, kernel::P3<double>{c.x(), c.y(), c.z()}, h);
}

double sq_dist_point_cylinder(const Vector3d& p, const Cylinder& cyl) {
  return kernel::sq_dist_point_cylinder(kernel::P3<double>{p.x(), p.y(), p.z()}, cyl.center,
                                        cyl.axis, cyl.half_length, cyl.radius);
}

namespace kernel {
ObbAxes obb_axes(const Vector3d& h, const Vector3d& center, const Eigen::Matrix3d& rot,
                 const Vector3d& e) {
  ObbAxes k;
  k.center = center;
  k.rot = rot;
  const Eigen::Matrix3d ar = rot.cwiseAbs().array() + kSatSlack;
  for (int i = 0; i < 3; ++i)
    k.face_a[i] = h[i] + (ar(i, 0) * e[0] + ar(i, 1) * e[1] + ar(i, 2) * e[2]);
  for (int j = 0; j < 3; ++j)
    k.face_b[j] = (ar(0, j) * h[0] + ar(1, j) * h[1] + ar(2, j) * h[2]) + e[j];
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      k.cross(i, j) =
          (h[i1] * ar(i2, j) + h[i2] * ar(i1, j)) + (e[j1] * ar(i, j2) + e[j2] * ar(i, j1));
    }
  }
  return k;
}
}  // namespace kernel

int cylinder_aligned_axis(const Cylinder& cyl) {
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    // Rounding noise from a quaternion (a tilt below 1e-9 rad) still counts as aligned.
    if (std::abs(cyl.axis[i]) < 1e-9 && std::abs(cyl.axis[j]) < 1e-9) return k;
  }
  return -1;
}

bool aabb_overlaps(const Vector3d& c, const Vector3d& h, const Box& box) {
  if (box.axis_aligned) {
    const Vector3d t = c - box.center;
    return std::abs(t.x()) <= h.x() + box.half.x() && std::abs(t.y()) <= h.y() + box.half.y() &&
           std::abs(t.z()) <= h.z() + box.half.z();
  }
  return kernel::aabb_obb_overlap(kernel::P3<double>{c.x(), c.y(), c.z()},
                                  kernel::obb_axes(h, box.center, box.rot, box.half));
}

bool aabb_overlaps(const Vector3d& c, const Vector3d& h, const Sphere& s) {
  return sq_dist_point_aabb(s.center, c, h) <= s.radius * s.radius;
}

bool aabb_overlaps(const Vector3d& c, const Vector3d& h, const Capsule& cap) {
  if (clear_of_bounding_box(c, h, cap.p0.cwiseMin(cap.p1) - Vector3d::Constant(cap.radius),
                            cap.p0.cwiseMax(cap.p1) + Vector3d::Constant(cap.radius)))
    return false;
  return sq_dist_segment_aabb(cap.p0, cap.p1, c, h) <= cap.radius * cap.radius;
}

bool aabb_overlaps(const Vector3d& c, const Vector3d& h, const Cylinder& cyl) {
  const int k = cylinder_aligned_axis(cyl);
  if (k < 0) {
    Vector3d ext;
    for (int i = 0; i < 3; ++i)
      ext[i] = std::abs(cyl.axis[i]) * cyl.half_length +
               cyl.radius * std::sqrt(std::max(0.0, 1 - cyl.axis[i] * cyl.axis[i]));
    if (clear_of_bounding_box(c, h, cyl.center - ext, cyl.center + ext)) return false;
    return Gjk(c, h, cyl).overlap();
  }
  return kernel::aabb_aligned_cylinder_overlap(kernel::P3<double>{c.x(), c.y(), c.z()}, h,
                                               cyl.center, k, cyl.half_length, cyl.radius);
}

bool aabb_overlaps_cylinder_gjk(const Vector3d& c, const Vector3d& h, const Cylinder& cyl) {
  return Gjk(c, h, cyl).overlap();
}

bool sphere_overlaps(const Vector3d& c, double r, const Box& box) {
  if (box.axis_aligned) return sq_dist_point_aabb(c, box.center, box.half) <= r * r;
  return kernel::sq_dist_point_obb(kernel::P3<double>{c.x(), c.y(), c.z()}, box.center, box.rot,
                                   box.half) <= r * r;
}

bool sphere_overlaps(const Vector3d& c, double r, const Sphere& s) {
  const double rr = r + s.radius;
  const Vector3d d = c - s.center;
  return d.x() * d.x() + d.y() * d.y() + d.z() * d.z() <= rr * rr;
}

bool sphere_overlaps(const Vector3d& c, double r, const Capsule& cap) {
  const double rr = r + cap.radius;
  return sq_dist_point_segment(c, cap.p0, cap.p1) <= rr * rr;
}

bool sphere_overlaps(const Vector3d& c, double r, const Cylinder& cyl) {
  return sq_dist_point_cylinder(c, cyl) <= r * r;
}

}  // namespace ropras3::planner::motion
