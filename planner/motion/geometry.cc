#include "planner/motion/geometry.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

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

}  // namespace

double sq_dist_point_aabb(const Vector3d& p, const Vector3d& c, const Vector3d& h) {
  double s = 0;
  for (int i = 0; i < 3; ++i) {
    const double g = std::max(0.0, std::abs(p[i] - c[i]) - h[i]);
    s += g * g;
  }
  return s;
}

double sq_dist_point_segment(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  const Vector3d u = b - a;
  const double uu = u.squaredNorm();
  double t = uu > 0 ? (p - a).dot(u) / uu : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * u - p).squaredNorm();
}

// f(t) = dist²(a + t(b - a), box) is convex and, between the (at most six) parameters where
// the segment crosses a face plane, a quadratic fixed by which side of each slab it is on.
// Its minimiser is therefore an end, a crossing, or the stationary point of one of the 26
// such quadratics: evaluating f at all of them and taking the least value is exact.
double sq_dist_segment_aabb(const Vector3d& a, const Vector3d& b, const Vector3d& c,
                            const Vector3d& h) {
  const Vector3d u = b - a;
  auto f = [&](double t) { return sq_dist_point_aabb(a + t * u, c, h); };
  double best = std::min(f(0), f(1));
  for (int i = 0; i < 3; ++i) {
    if (u[i] == 0) continue;
    for (int s = -1; s <= 1; s += 2) {
      const double t = (c[i] + s * h[i] - a[i]) / u[i];
      if (t > 0 && t < 1) best = std::min(best, f(t));
    }
  }
  for (int code = 0; code < 27; ++code) {
    double num = 0, den = 0;
    for (int i = 0, k = code; i < 3; ++i, k /= 3) {
      const int side = k % 3 - 1;  // -1 below the slab, 0 inside (inactive), +1 above
      if (side == 0) continue;
      num += (a[i] - (c[i] + side * h[i])) * u[i];
      den += u[i] * u[i];
    }
    if (den > 0) best = std::min(best, f(std::clamp(-num / den, 0.0, 1.0)));
  }
  return best;
}

double sq_dist_point_cylinder(const Vector3d& p, const Cylinder& cyl) {
  const Vector3d d = p - cyl.center;
  const double along = d.dot(cyl.axis);
  const double radial = (d - along * cyl.axis).norm();
  const double gr = std::max(0.0, radial - cyl.radius);
  const double ga = std::max(0.0, std::abs(along) - cyl.half_length);
  return gr * gr + ga * ga;
}

int cylinder_aligned_axis(const Cylinder& cyl) {
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    // Rounding noise from a quaternion (a tilt below 1e-9 rad) still counts as aligned.
    if (std::abs(cyl.axis[i]) < 1e-9 && std::abs(cyl.axis[j]) < 1e-9) return k;
  }
  return -1;
}

bool aabb_overlaps(const Vector3d& c, const Vector3d& h, const Box& box) {
  const Vector3d t = c - box.center;
  if (box.axis_aligned) return (t.array().abs() <= (h + box.half).array()).all();
  // Separating axis test: the robot's axes are the world axes, so R = box.rot directly.
  const Eigen::Matrix3d& r = box.rot;
  const Eigen::Matrix3d ar = r.cwiseAbs().array() + kSatSlack;
  const Vector3d& e = box.half;
  for (int i = 0; i < 3; ++i)
    if (std::abs(t[i]) > h[i] + ar.row(i).dot(e)) return false;
  for (int j = 0; j < 3; ++j)
    if (std::abs(t.dot(r.col(j))) > ar.col(j).dot(h) + e[j]) return false;
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      // Axis e_i x b_j.
      const double dist = std::abs(t[i2] * r(i1, j) - t[i1] * r(i2, j));
      const double ra = h[i1] * ar(i2, j) + h[i2] * ar(i1, j);
      const double rb = e[j1] * ar(i, j2) + e[j2] * ar(i, j1);
      if (dist > ra + rb) return false;
    }
  }
  return true;
}

bool aabb_overlaps(const Vector3d& c, const Vector3d& h, const Sphere& s) {
  return sq_dist_point_aabb(s.center, c, h) <= s.radius * s.radius;
}

bool aabb_overlaps(const Vector3d& c, const Vector3d& h, const Capsule& cap) {
  return sq_dist_segment_aabb(cap.p0, cap.p1, c, h) <= cap.radius * cap.radius;
}

bool aabb_overlaps(const Vector3d& c, const Vector3d& h, const Cylinder& cyl) {
  const int k = cylinder_aligned_axis(cyl);
  if (k < 0) return Gjk(c, h, cyl).overlap();
  // An axis-aligned cylinder: its interval along k, and a disc against a rectangle across.
  if (std::abs(c[k] - cyl.center[k]) > h[k] + cyl.half_length) return false;
  double s = 0;
  for (int i = 0; i < 3; ++i) {
    if (i == k) continue;
    const double g = std::max(0.0, std::abs(c[i] - cyl.center[i]) - h[i]);
    s += g * g;
  }
  return s <= cyl.radius * cyl.radius;
}

bool aabb_overlaps_cylinder_gjk(const Vector3d& c, const Vector3d& h, const Cylinder& cyl) {
  return Gjk(c, h, cyl).overlap();
}

bool sphere_overlaps(const Vector3d& c, double r, const Box& box) {
  const Vector3d local = box.axis_aligned ? Vector3d(c - box.center)
                                          : Vector3d(box.rot.transpose() * (c - box.center));
  return sq_dist_point_aabb(local, Vector3d::Zero(), box.half) <= r * r;
}

bool sphere_overlaps(const Vector3d& c, double r, const Sphere& s) {
  const double rr = r + s.radius;
  return (c - s.center).squaredNorm() <= rr * rr;
}

bool sphere_overlaps(const Vector3d& c, double r, const Capsule& cap) {
  const double rr = r + cap.radius;
  return sq_dist_point_segment(c, cap.p0, cap.p1) <= rr * rr;
}

bool sphere_overlaps(const Vector3d& c, double r, const Cylinder& cyl) {
  return sq_dist_point_cylinder(c, cyl) <= r * r;
}

}  // namespace ropras3::planner::motion
