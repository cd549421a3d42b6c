// Overlap kernels written once for a scalar `double` and for a SIMD vector of robot centres
// (one configuration per lane, struct-of-arrays). The scalar checker instantiates them with
// double, the SIMD checker with Lanes, so both make the same floating-point decisions, even
// for robots exactly touching an obstacle. Touching always counts as overlapping.
#pragma once

// Both checkers must round alike, so no translation unit may fuse the kernels' multiply-adds:
// planner/CMakeLists.txt compiles everything that links the planner with -ffp-contract=off and
// defines this macro beside it.
#ifndef ROPRAS3_FP_CONTRACT_OFF
#error \
    "planner/motion/kernels.h needs -ffp-contract=off (link ropras3_planner, see planner/CMakeLists.txt)"
#endif

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <experimental/simd>

namespace ropras3::planner::motion {

namespace stdx = std::experimental;
using Lanes = stdx::native_simd<double>;
using LaneMask = Lanes::mask_type;
inline constexpr int kLanes = int(Lanes::size());

namespace kernel {

// GCC 12 reports the deliberately undefined pass-through operand of the masked AVX-512
// instructions that stdx::sqrt and the float conversions below expand to as (maybe)
// uninitialised; it is not. (Their callers use these wrappers, so that the warning stays on.)
// Clang (the fuzz targets) has no -Wmaybe-uninitialized and warns of the unknown option.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#if !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

inline double vabs(double x) {
  return std::abs(x);
}
inline Lanes vabs(const Lanes& x) {
  return stdx::abs(x);
}
inline double vmax(double a, double b) {
  return std::max(a, b);
}
inline Lanes vmax(const Lanes& a, const Lanes& b) {
  return stdx::max(a, b);
}
inline double vmin(double a, double b) {
  return std::min(a, b);
}
inline Lanes vmin(const Lanes& a, const Lanes& b) {
  return stdx::min(a, b);
}
inline double vsqrt(double x) {
  return std::sqrt(x);
}
inline Lanes vsqrt(const Lanes& x) {
  return stdx::sqrt(x);
}
inline stdx::native_simd<float> vsqrt(const stdx::native_simd<float>& x) {
  return stdx::sqrt(x);
}
// kLanes doubles from `from` rounded to nearest floats into `to` (one vector conversion).
inline void round_to_floats(const double* from, float* to) {
  stdx::static_simd_cast<stdx::rebind_simd_t<float, Lanes>>(Lanes(from, stdx::element_aligned))
      .copy_to(to, stdx::element_aligned);
}
// The lanes of m as bytes, 1 where set and 0 elsewhere (bools' representation), stored at `to`
// in one vector store.
inline void store_flags(const stdx::native_simd_mask<float>& m, unsigned char* to) {
  stdx::native_simd<float> v(0.0f);
  stdx::where(m, v) = 1.0f;
  stdx::static_simd_cast<stdx::rebind_simd_t<unsigned char, stdx::native_simd<float>>>(v).copy_to(
      to, stdx::element_aligned);
}
inline double select(bool m, double a, double b) {
  return m ? a : b;
}
inline Lanes select(const LaneMask& m, const Lanes& a, const Lanes& b) {
  Lanes r = b;
  stdx::where(m, r) = a;
  return r;
}
template <class T>
T clamp01(const T& t) {
  return vmin(vmax(t, T(0.0)), T(1.0));
}

// a + (b - a) t: the sample points of a motion, computed the same way by both checkers.
template <class T>
T lerp(double a, double b, const T& t) {
  return a + (b - a) * t;
}

// A point (or one point per lane).
template <class T>
struct P3 {
  T x, y, z;
};

template <class T, class U>
auto dot3(const T& ax, const T& ay, const T& az, const U& bx, const U& by, const U& bz) {
  return ax * bx + ay * by + az * bz;
}

// sum_i max(0, |d_i| - h_i)^2: the squared distance from c + d to the box |x - c| <= h.
template <class T>
T sq_excess(const T& dx, const T& dy, const T& dz, const Eigen::Vector3d& h) {
  const T gx = vmax(T(0.0), vabs(dx) - h.x());
  const T gy = vmax(T(0.0), vabs(dy) - h.y());
  const T gz = vmax(T(0.0), vabs(dz) - h.z());
  return gx * gx + gy * gy + gz * gz;
}

// The same with the half-extents per lane (obstacles in the lanes, one centre broadcast).
template <class T>
T sq_excess(const T& dx, const T& dy, const T& dz, const T& hx, const T& hy, const T& hz) {
  const T gx = vmax(T(0.0), vabs(dx) - hx);
  const T gy = vmax(T(0.0), vabs(dy) - hy);
  const T gz = vmax(T(0.0), vabs(dz) - hz);
  return gx * gx + gy * gy + gz * gz;
}

// The separating-axis constants of an axis-aligned box of half-extents h against a rotated
// box: per axis, the sum of the two projected radii (with a small slack on the cross axes'
// |R| so rounding never invents a separation of near-parallel edges).
struct ObbAxes {
  Eigen::Vector3d center;
  Eigen::Matrix3d rot;     // world-from-box
  Eigen::Vector3d face_a;  // world axes
  Eigen::Vector3d face_b;  // box axes
  Eigen::Matrix3d cross;   // axis e_i x b_j
};
ObbAxes obb_axes(const Eigen::Vector3d& h, const Eigen::Vector3d& center,
                 const Eigen::Matrix3d& rot, const Eigen::Vector3d& half);

template <class T>
auto aabb_obb_overlap(const P3<T>& p, const ObbAxes& k) {
  const T t[3] = {p.x - k.center.x(), p.y - k.center.y(), p.z - k.center.z()};
  const Eigen::Matrix3d& r = k.rot;
  auto sep = vabs(t[0]) > k.face_a[0];
  sep = sep || vabs(t[1]) > k.face_a[1];
  sep = sep || vabs(t[2]) > k.face_a[2];
  for (int j = 0; j < 3; ++j)
    sep = sep || vabs(dot3(t[0], t[1], t[2], r(0, j), r(1, j), r(2, j))) > k.face_b[j];
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j)
      sep = sep || vabs(t[i2] * r(i1, j) - t[i1] * r(i2, j)) > k.cross(i, j);
  }
  return !sep;
}

// Squared distance from the box |x - c| <= h (c per lane) to the segment a-b. The minimiser
// of this convex piecewise quadratic in the segment parameter is an end, a face-plane
// crossing, or the stationary point of one of the 27 sign patterns' quadratics; the least
// value over all of them is exact.
template <class T>
T sq_dist_segment_aabb(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const P3<T>& c,
                       const Eigen::Vector3d& h) {
  const Eigen::Vector3d u = b - a;
  const T cc[3] = {c.x, c.y, c.z};
  auto f = [&](const T& t) {
    return sq_excess(T(a.x() + t * u.x()) - c.x, T(a.y() + t * u.y()) - c.y,
                     T(a.z() + t * u.z()) - c.z, h);
  };
  T best = vmin(f(T(0.0)), f(T(1.0)));
  for (int i = 0; i < 3; ++i) {
    if (u[i] == 0) continue;
    for (int s = -1; s <= 1; s += 2) {
      const T t = (cc[i] + s * h[i] - a[i]) / u[i];
      // Outside (0, 1) the crossing is replaced by the end t = 0, already counted.
      best = vmin(best, f(select(t > 0.0 && t < 1.0, t, T(0.0))));
    }
  }
  for (int code = 0; code < 27; ++code) {
    T num(0.0);
    double den = 0;
    for (int i = 0, k = code; i < 3; ++i, k /= 3) {
      const int side = k % 3 - 1;  // -1 below the slab, 0 inside (no term), +1 above
      if (side == 0) continue;
      num = num + (a[i] - (cc[i] + side * h[i])) * u[i];
      den += u[i] * u[i];
    }
    if (den > 0) best = vmin(best, f(clamp01(T(-num / den))));
  }
  return best;
}

// Squared distance from p to the segment a-b.
template <class T>
T sq_dist_point_segment(const P3<T>& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d u = b - a;
  const double uu = u.x() * u.x() + u.y() * u.y() + u.z() * u.z();
  T t(0.0);
  if (uu > 0) t = clamp01(T(dot3(p.x - a.x(), p.y - a.y(), p.z - a.z(), u.x(), u.y(), u.z()) / uu));
  const T qx = a.x() + t * u.x() - p.x, qy = a.y() + t * u.y() - p.y, qz = a.z() + t * u.z() - p.z;
  return qx * qx + qy * qy + qz * qz;
}

// Squared distance from p to the solid cylinder (centre, unit axis, half-length, radius).
template <class T>
T sq_dist_point_cylinder(const P3<T>& p, const Eigen::Vector3d& center, const Eigen::Vector3d& axis,
                         double half_length, double radius) {
  const T dx = p.x - center.x(), dy = p.y - center.y(), dz = p.z - center.z();
  const T along = dot3(dx, dy, dz, axis.x(), axis.y(), axis.z());
  const T rx = dx - along * axis.x(), ry = dy - along * axis.y(), rz = dz - along * axis.z();
  const T gr = vmax(T(0.0), vsqrt(rx * rx + ry * ry + rz * rz) - radius);
  const T ga = vmax(T(0.0), vabs(along) - half_length);
  return gr * gr + ga * ga;
}

// A box (half-extents h, centre p) against a cylinder whose axis lies along world axis k.
template <class T>
auto aabb_aligned_cylinder_overlap(const P3<T>& p, const Eigen::Vector3d& h,
                                   const Eigen::Vector3d& center, int k, double half_length,
                                   double radius) {
  const T d[3] = {p.x - center.x(), p.y - center.y(), p.z - center.z()};
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  const T gi = vmax(T(0.0), vabs(d[i]) - h[i]);
  const T gj = vmax(T(0.0), vabs(d[j]) - h[j]);
  return vabs(d[k]) <= h[k] + half_length && gi * gi + gj * gj <= radius * radius;
}

// Squared distance from p to a rotated box, measured in the box's frame.
template <class T>
T sq_dist_point_obb(const P3<T>& p, const Eigen::Vector3d& center, const Eigen::Matrix3d& rot,
                    const Eigen::Vector3d& half) {
  const T tx = p.x - center.x(), ty = p.y - center.y(), tz = p.z - center.z();
  return sq_excess(T(dot3(tx, ty, tz, rot(0, 0), rot(1, 0), rot(2, 0))),
                   T(dot3(tx, ty, tz, rot(0, 1), rot(1, 1), rot(2, 1))),
                   T(dot3(tx, ty, tz, rot(0, 2), rot(1, 2), rot(2, 2))), half);
}

#pragma GCC diagnostic pop

}  // namespace kernel
}  // namespace ropras3::planner::motion
