#include "planner/motion/simd_checker.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "planner/motion/geometry.h"
#include "planner/motion/scalar_checker.h"

namespace ropras3::planner::motion {

namespace {

using Eigen::Vector3d;
using P = kernel::P3<Lanes>;

enum Kind { kAabb = 0, kObb = 1, kSphere = 2, kCapsule = 3, kCylinder = 4 };

// The broad phase is conservative: bounding boxes grow by more than any rounding of the
// sample points could move them, so it never drops an obstacle the kernels would report.
Vector3d slack(const Vector3d& v) {
  return (1e-9 + 1e-12 * v.array().abs()).matrix();
}

const Lanes kLaneIndex([](auto i) { return double(i); });

P lerp(const Vector3d& a, const Vector3d& b, const Lanes& t) {
  return {kernel::lerp(a.x(), b.x(), t), kernel::lerp(a.y(), b.y(), t),
          kernel::lerp(a.z(), b.z(), t)};
}

}  // namespace

void SimdChecker::CullBoxes::add(const Vector3d& l, const Vector3d& h) {
  for (int i = 0; i < 3; ++i) {
    lo[i].push_back(l[i]);
    hi[i].push_back(h[i]);
  }
  ++count;
}

void SimdChecker::CullBoxes::pad() {
  // Empty boxes (lo > hi) never overlap a query.
  while (lo[0].size() % kLanes != 0)
    for (int i = 0; i < 3; ++i) {
      lo[i].push_back(std::numeric_limits<double>::infinity());
      hi[i].push_back(-std::numeric_limits<double>::infinity());
    }
}

void SimdChecker::add_cull(int kind, const Vector3d& lo, const Vector3d& hi) {
  cull_[kind].add(lo - extent_ - slack(lo), hi + extent_ + slack(hi));
}

SimdChecker::SimdChecker(const Scene& scene, bool broad_phase)
    : robot_(scene.robot), bounds_(scene.bounds), broad_phase_(broad_phase) {
  validate_robot(robot_);
  const bool box_robot = robot_.shape == RobotShape::Box;
  extent_ = box_robot ? robot_.half : Vector3d::Constant(robot_.radius);
  for (const Box& b : scene.boxes) {
    if (b.axis_aligned) {
      aabbs_.push_back({b.center, box_robot ? Vector3d(robot_.half + b.half) : b.half});
      add_cull(kAabb, b.center - b.half, b.center + b.half);
    } else {
      if (box_robot)
        obb_axes_.push_back(kernel::obb_axes(robot_.half, b.center, b.rot, b.half));
      else
        obbs_.push_back(b);
      const Vector3d ext = b.rot.cwiseAbs() * b.half;
      add_cull(kObb, b.center - ext, b.center + ext);
    }
  }
  for (const Sphere& s : scene.spheres) {
    spheres_.push_back(s);
    const Vector3d r = Vector3d::Constant(s.radius);
    add_cull(kSphere, s.center - r, s.center + r);
  }
  for (const Capsule& c : scene.capsules) {
    capsules_.push_back(c);
    const Vector3d r = Vector3d::Constant(c.radius);
    add_cull(kCapsule, c.p0.cwiseMin(c.p1) - r, c.p0.cwiseMax(c.p1) + r);
  }
  for (const Cylinder& c : scene.cylinders) {
    cylinders_.push_back({c, cylinder_aligned_axis(c)});
    Vector3d ext;
    for (int i = 0; i < 3; ++i)
      ext[i] = std::abs(c.axis[i]) * c.half_length +
               c.radius * std::sqrt(std::max(0.0, 1 - c.axis[i] * c.axis[i]));
    add_cull(kCylinder, c.center - ext, c.center + ext);
  }
  for (auto& k : cull_) k.pad();
}

void SimdChecker::gather(const Vector3d& lo, const Vector3d& hi, Candidates& out, bool cull) const {
  int n = 0;
  for (int kind = 0; kind < kKinds; ++kind) {
    out.begin[kind] = n;
    out.all[kind] = false;
    const CullBoxes& cb = cull_[kind];
    if (!cull || !broad_phase_) {
      out.all[kind] = cb.count > 0;
      continue;
    }
    for (std::size_t i = 0; i < cb.lo[0].size(); i += kLanes) {
      LaneMask m(true);
      for (int a = 0; a < 3; ++a) {
        const Lanes l(&cb.lo[a][i], stdx::element_aligned), h(&cb.hi[a][i], stdx::element_aligned);
        m = m && l <= hi[a] && h >= lo[a];
      }
      if (stdx::none_of(m)) continue;
      for (int k = 0; k < kLanes; ++k) {
        if (!m[k]) continue;
        if (n == Candidates::kCapacity) {
          out.all[kind] = true;
          break;
        }
        out.index[n++] = std::uint32_t(i + k);
      }
      if (out.all[kind]) break;
    }
    if (out.all[kind]) n = out.begin[kind];
  }
  out.begin[kKinds] = n;
}

LaneMask SimdChecker::out_of_bounds(const P& p) const {
  LaneMask m = p.x - extent_.x() < bounds_.lo.x() || p.x + extent_.x() > bounds_.hi.x() ||
               p.y - extent_.y() < bounds_.lo.y() || p.y + extent_.y() > bounds_.hi.y();
  if (robot_.dims == 3)
    m = m || p.z - extent_.z() < bounds_.lo.z() || p.z + extent_.z() > bounds_.hi.z();
  return m;
}

// Runs body(i) for each candidate obstacle index of one kind; stops when it returns true.
template <class F>
static void for_candidates(const SimdChecker::Candidates& c, int kind, std::size_t count, F body) {
  if (c.all[kind]) {
    for (std::size_t i = 0; i < count; ++i)
      if (body(i)) return;
    return;
  }
  for (int j = c.begin[kind]; j < c.begin[kind + 1]; ++j)
    if (body(c.index[j])) return;
}

template <bool kBoxRobot>
LaneMask SimdChecker::hits(const P& p, const Candidates& cand, bool any_exit) const {
  LaneMask m(false);
  bool done = false;
  // Stop early once a lane hits (motions) or once every lane does (batches of states).
  auto add = [&](const LaneMask& hit) {
    m = m || hit;
    done = any_exit ? stdx::any_of(m) : stdx::all_of(m);
    return done;
  };
  for_candidates(cand, kAabb, aabbs_.size(), [&](std::size_t i) {
    const AabbObs& o = aabbs_[i];
    if constexpr (kBoxRobot)
      return add(kernel::vabs(p.x - o.center.x()) <= o.limit.x() &&
                 kernel::vabs(p.y - o.center.y()) <= o.limit.y() &&
                 kernel::vabs(p.z - o.center.z()) <= o.limit.z());
    else
      return add(kernel::sq_excess(p.x - o.center.x(), p.y - o.center.y(), p.z - o.center.z(),
                                   o.limit) <= robot_.radius * robot_.radius);
  });
  if (done) return m;
  for_candidates(cand, kObb, kBoxRobot ? obb_axes_.size() : obbs_.size(), [&](std::size_t i) {
    if constexpr (kBoxRobot)
      return add(kernel::aabb_obb_overlap(p, obb_axes_[i]));
    else
      return add(kernel::sq_dist_point_obb(p, obbs_[i].center, obbs_[i].rot, obbs_[i].half) <=
                 robot_.radius * robot_.radius);
  });
  if (done) return m;
  for_candidates(cand, kSphere, spheres_.size(), [&](std::size_t i) {
    const Sphere& s = spheres_[i];
    if constexpr (kBoxRobot) {
      return add(kernel::sq_excess(s.center.x() - p.x, s.center.y() - p.y, s.center.z() - p.z,
                                   robot_.half) <= s.radius * s.radius);
    } else {
      const double rr = robot_.radius + s.radius;
      const Lanes dx = p.x - s.center.x(), dy = p.y - s.center.y(), dz = p.z - s.center.z();
      return add(dx * dx + dy * dy + dz * dz <= rr * rr);
    }
  });
  if (done) return m;
  for_candidates(cand, kCapsule, capsules_.size(), [&](std::size_t i) {
    const Capsule& c = capsules_[i];
    if constexpr (kBoxRobot) {
      return add(kernel::sq_dist_segment_aabb(c.p0, c.p1, p, robot_.half) <= c.radius * c.radius);
    } else {
      const double rr = robot_.radius + c.radius;
      return add(kernel::sq_dist_point_segment(p, c.p0, c.p1) <= rr * rr);
    }
  });
  if (done) return m;
  for_candidates(cand, kCylinder, cylinders_.size(), [&](std::size_t i) {
    const Cylinder& c = cylinders_[i].cyl;
    if constexpr (kBoxRobot) {
      const int k = cylinders_[i].aligned_axis;
      if (k >= 0)
        return add(kernel::aabb_aligned_cylinder_overlap(p, robot_.half, c.center, k, c.half_length,
                                                         c.radius));
      // Tilted cylinders against a box need GJK, which runs lane by lane.
      LaneMask hit(false);
      for (int l = 0; l < kLanes; ++l)
        hit[l] = aabb_overlaps_cylinder_gjk(Vector3d(p.x[l], p.y[l], p.z[l]), robot_.half, c);
      return add(hit);
    } else {
      return add(kernel::sq_dist_point_cylinder(p, c.center, c.axis, c.half_length, c.radius) <=
                 robot_.radius * robot_.radius);
    }
  });
  return m;
}

LaneMask SimdChecker::invalid(const P& p, const Candidates& cand, bool any_exit) const {
  const LaneMask oob = out_of_bounds(p);
  if (any_exit ? stdx::any_of(oob) : stdx::all_of(oob)) return oob;
  const LaneMask hit = robot_.shape == RobotShape::Box ? hits<true>(p, cand, any_exit)
                                                       : hits<false>(p, cand, any_exit);
  return oob || hit;
}

bool SimdChecker::valid(const Vector3d& c) const {
  Candidates cand;
  gather(c, c, cand);
  return stdx::none_of(invalid(P{Lanes(c.x()), Lanes(c.y()), Lanes(c.z())}, cand, true));
}

void SimdChecker::valid_many(const double* xs, const double* ys, const double* zs, std::size_t n,
                             bool* out) const {
  Candidates cand;
  for (std::size_t i = 0; i < n; i += kLanes) {
    const std::size_t m = std::min<std::size_t>(kLanes, n - i);
    // Short final batches repeat their last centre in the spare lanes.
    P p{Lanes([&](auto k) { return xs[i + std::min<std::size_t>(k, m - 1)]; }),
        Lanes([&](auto k) { return ys[i + std::min<std::size_t>(k, m - 1)]; }),
        Lanes([&](auto k) { return zs[i + std::min<std::size_t>(k, m - 1)]; })};
    const Vector3d lo(stdx::hmin(p.x), stdx::hmin(p.y), stdx::hmin(p.z));
    const Vector3d hi(stdx::hmax(p.x), stdx::hmax(p.y), stdx::hmax(p.z));
    gather(lo, hi, cand);
    const LaneMask bad = invalid(p, cand, false);
    for (std::size_t k = 0; k < m; ++k) out[i + k] = !bad[k];
  }
}

bool SimdChecker::motion_valid(const Vector3d& a, const Vector3d& b, double resolution,
                               std::uint64_t* states) const {
  if (!(resolution > 0))
    throw std::invalid_argument(
        fmt::format("motion_valid: resolution = {} must be > 0", resolution));
  const int n = int(std::ceil((b - a).norm() / resolution));
  Candidates cand;
  gather(a.cwiseMin(b), a.cwiseMax(b), cand);
  // Sample points 0..n; lane k owns the chunk [k * stride, (k + 1) * stride) and walks it
  // from its far end back towards its start.
  const int stride = (n + kLanes) / kLanes;
  const Lanes first = kLaneIndex * double(stride) + double(stride - 1);
  for (int j = 0; j < stride; ++j) {
    const Lanes idx = kernel::vmin(first - double(j), Lanes(double(n)));
    const Lanes t = n > 0 ? Lanes(idx / double(n)) : Lanes(0.0);
    P p = lerp(a, b, t);
    const LaneMask at_end = idx == double(n);
    stdx::where(at_end, p.x) = b.x();
    stdx::where(at_end, p.y) = b.y();
    stdx::where(at_end, p.z) = b.z();
    if (states) *states += kLanes;
    if (stdx::any_of(invalid(p, cand, true))) return false;
  }
  return true;
}

bool SimdChecker::team_valid(std::span<const double> q) const {
  return team_motion_valid(q, q, 1.0);
}

namespace {
constexpr int kMaxTeam = 8;
}

// The lanes' team configurations a + (b - a) idx / n (b exactly at idx = n) that are invalid.
LaneMask SimdChecker::team_invalid(std::span<const double> a, std::span<const double> b, int n,
                                   const Lanes& idx, const Candidates* cand) const {
  const int count = robot_.count;
  const Lanes t = n > 0 ? Lanes(idx / double(n)) : Lanes(0.0);
  const LaneMask at_end = idx == double(n);
  std::array<P, kMaxTeam> p;
  LaneMask bad(false);
  for (int r = 0; r < count; ++r) {
    const Vector3d ar(a[3 * r], a[3 * r + 1], a[3 * r + 2]);
    const Vector3d br(b[3 * r], b[3 * r + 1], b[3 * r + 2]);
    p[r] = lerp(ar, br, t);
    stdx::where(at_end, p[r].x) = br.x();
    stdx::where(at_end, p[r].y) = br.y();
    stdx::where(at_end, p[r].z) = br.z();
    bad = bad || invalid(p[r], cand[r], false);
  }
  for (int r = 0; r < count; ++r)
    for (int s = r + 1; s < count; ++s) {
      const Lanes dx = p[r].x - p[s].x, dy = p[r].y - p[s].y, dz = p[r].z - p[s].z;
      if (robot_.shape == RobotShape::Box) {
        bad = bad ||
              (kernel::vabs(dx) <= 2 * robot_.half.x() && kernel::vabs(dy) <= 2 * robot_.half.y() &&
               kernel::vabs(dz) <= 2 * robot_.half.z());
      } else {
        const double d = 2 * robot_.radius;
        bad = bad || dx * dx + dy * dy + dz * dz <= d * d;
      }
    }
  return bad;
}

int SimdChecker::team_segments(std::span<const double> a, std::span<const double> b,
                               double resolution, const char* who, Candidates* cand) const {
  const int count = robot_.count;
  check_team_size(a.size(), count);
  check_team_size(b.size(), count);
  if (!(resolution > 0))
    throw std::invalid_argument(fmt::format("{}: resolution = {} must be > 0", who, resolution));
  if (count > kMaxTeam)
    throw std::invalid_argument(
        fmt::format("scene.robot.count = {}: teams of at most {} robots", count, kMaxTeam));
  for (int r = 0; r < count; ++r) {
    const Vector3d ar(a[3 * r], a[3 * r + 1], a[3 * r + 2]);
    const Vector3d br(b[3 * r], b[3 * r + 1], b[3 * r + 2]);
    gather(ar.cwiseMin(br), ar.cwiseMax(br), cand[r]);
  }
  return int(std::ceil(config_distance(a, b) / resolution));
}

bool SimdChecker::team_motion_valid(std::span<const double> a, std::span<const double> b,
                                    double resolution, std::uint64_t* states) const {
  std::array<Candidates, kMaxTeam> cand;
  const int n = team_segments(a, b, resolution, "team_motion_valid", cand.data());
  const int stride = (n + kLanes) / kLanes;
  const Lanes first = kLaneIndex * double(stride) + double(stride - 1);
  for (int j = 0; j < stride; ++j) {
    const Lanes idx = kernel::vmin(first - double(j), Lanes(double(n)));
    if (states) *states += kLanes;
    if (stdx::any_of(team_invalid(a, b, n, idx, cand.data()))) return false;
  }
  return true;
}

int SimdChecker::team_valid_prefix(std::span<const double> a, std::span<const double> b,
                                   double resolution, int* segments, std::uint64_t* states) const {
  std::array<Candidates, kMaxTeam> cand;
  const int n = team_segments(a, b, resolution, "team_valid_prefix", cand.data());
  *segments = n;
  for (int base = 0; base <= n; base += kLanes) {
    const Lanes idx = kernel::vmin(kLaneIndex + double(base), Lanes(double(n)));
    if (states) *states += kLanes;
    const LaneMask bad = team_invalid(a, b, n, idx, cand.data());
    if (stdx::any_of(bad)) return base + stdx::find_first_set(bad);
  }
  return n + 1;
}

int SimdChecker::valid_prefix(const Vector3d& a, const Vector3d& b, double resolution,
                              int* segments, std::uint64_t* states) const {
  if (!(resolution > 0))
    throw std::invalid_argument(
        fmt::format("valid_prefix: resolution = {} must be > 0", resolution));
  const int n = int(std::ceil((b - a).norm() / resolution));
  *segments = n;
  Candidates cand;
  gather(a.cwiseMin(b), a.cwiseMax(b), cand);
  for (int base = 0; base <= n; base += kLanes) {
    const Lanes idx = kernel::vmin(kLaneIndex + double(base), Lanes(double(n)));
    const Lanes t = n > 0 ? Lanes(idx / double(n)) : Lanes(0.0);
    P p = lerp(a, b, t);
    const LaneMask at_end = idx == double(n);
    stdx::where(at_end, p.x) = b.x();
    stdx::where(at_end, p.y) = b.y();
    stdx::where(at_end, p.z) = b.z();
    if (states) *states += kLanes;
    const LaneMask bad = invalid(p, cand, false);
    if (stdx::any_of(bad)) return base + stdx::find_first_set(bad);
  }
  return n + 1;
}

}  // namespace ropras3::planner::motion
