#include "planner/motion/simd_checker.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "planner/motion/geometry.h"
#include "planner/motion/scalar_checker.h"

namespace ropras3::planner::motion {

namespace {

using Eigen::Vector3d;

enum Kind { kAabb = 0, kObb = 1, kSphere = 2, kCapsule = 3, kCylinder = 4 };

// The broad phase is conservative: bounding boxes grow by more than any rounding of the
// sample points (or of the slab test's parameters) could move them, so it never drops an
// obstacle the kernels would report.
Vector3d slack(const Vector3d& v) {
  return (1e-9 + 1e-12 * v.array().abs()).matrix();
}

// Grid size: about this many cells per obstacle (measured in bench_motion: finer grids gather
// fewer candidates per motion but visit more cells), within these caps.
constexpr double kCellsPerObstacle = 8;
constexpr double kMaxCells = 1 << 18;
constexpr int kMaxCellsPerAxis = 1024;
constexpr int kMaxTeam = 8;

const Lanes kLaneIndex([](auto i) { return double(i); });

bool finite3(const Vector3d& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

// Whether the segment a + t u, t in [0, 1], meets the box [lo, hi] (slab test). A NaN
// parameter (u tiny enough that a division overflows against a zero) keeps the box.
bool segment_meets_box(const Vector3d& a, const Vector3d& u, const Vector3d& lo,
                       const Vector3d& hi) {
  double t0 = 0, t1 = 1;
  for (int i = 0; i < 3; ++i) {
    if (u[i] == 0) {
      if (a[i] < lo[i] || a[i] > hi[i]) return false;
      continue;
    }
    double ta = (lo[i] - a[i]) / u[i], tb = (hi[i] - a[i]) / u[i];
    if (ta > tb) std::swap(ta, tb);
    if (ta > t0) t0 = ta;
    if (tb < t1) t1 = tb;
    if (t0 > t1) return false;
  }
  return true;
}

bool boxes_meet(const Vector3d& alo, const Vector3d& ahi, const Vector3d& blo,
                const Vector3d& bhi) {
  return (alo.array() <= bhi.array()).all() && (blo.array() <= ahi.array()).all();
}

Vector3d robot_of(std::span<const double> q, int r) {
  return {q[3 * r], q[3 * r + 1], q[3 * r + 2]};
}

}  // namespace

int SimdChecker::Grid::coord(double v, int axis) const {
  const double f = (v - origin[axis]) * inv[axis];
  if (!(f > 0)) return 0;  // below the grid (or NaN)
  if (f >= double(n[axis] - 1)) return n[axis] - 1;
  return int(f);
}

void SimdChecker::add_cull(int kind, const Vector3d& lo, const Vector3d& hi) {
  cull_[kind].lo.push_back(lo - extent_ - slack(lo));
  cull_[kind].hi.push_back(hi + extent_ + slack(hi));
}

std::size_t SimdChecker::kind_size(int kind) const {
  return cull_[kind].lo.size();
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
  build_grid();
}

void SimdChecker::build_grid() {
  Grid& g = grid_;
  std::size_t obstacles = 0;
  for (int k = 0; k < kKinds; ++k) obstacles += kind_size(k);
  const int dims = robot_.dims == 2 ? 2 : 3;
  g.origin = bounds_.lo;
  const Vector3d size = bounds_.hi - bounds_.lo;
  if (broad_phase_ && obstacles > 0 && (size.head(dims).array() > 0).all()) {
    double volume = 1;
    for (int a = 0; a < dims; ++a) volume *= size[a];
    const double cells = std::clamp(kCellsPerObstacle * double(obstacles), 1.0, kMaxCells);
    const double edge = std::pow(volume / cells, 1.0 / dims);
    for (int a = 0; a < dims; ++a) {
      g.n[a] = int(std::clamp(std::ceil(size[a] / edge), 1.0, double(kMaxCellsPerAxis)));
      g.inv[a] = g.n[a] / size[a];
    }
  }
  const std::size_t cells = std::size_t(g.n[0]) * g.n[1] * g.n[2];
  for (int k = 0; k < kKinds; ++k) {
    const std::size_t count = kind_size(k);
    if (count == 0) continue;
    std::vector<std::array<int, 3>> last(count);
    g.first[k].resize(count);
    std::vector<std::uint32_t> per_cell(cells + 1, 0);
    for (std::size_t i = 0; i < count; ++i)
      for (int a = 0; a < 3; ++a) {
        g.first[k][i][a] = g.coord(cull_[k].lo[i][a], a);
        last[i][a] = g.coord(cull_[k].hi[i][a], a);
      }
    auto for_cells = [&](std::size_t i, auto f) {
      for (int z = g.first[k][i][2]; z <= last[i][2]; ++z)
        for (int y = g.first[k][i][1]; y <= last[i][1]; ++y)
          for (int x = g.first[k][i][0]; x <= last[i][0]; ++x) f(g.cell(x, y, z));
    };
    for (std::size_t i = 0; i < count; ++i) for_cells(i, [&](int c) { ++per_cell[c + 1]; });
    for (std::size_t c = 0; c < cells; ++c) per_cell[c + 1] += per_cell[c];
    g.start[k] = per_cell;
    g.items[k].resize(per_cell[cells]);
    for (std::size_t i = 0; i < count; ++i)
      for_cells(i, [&](int c) { g.items[k][per_cell[c]++] = std::uint32_t(i); });
  }
  // The axis-aligned boxes of each cell as padded coordinate arrays (padding never overlaps).
  g.aabb_start.assign(cells + 1, 0);
  if (!aabbs_.empty() && broad_phase_) {
    for (std::size_t c = 0; c < cells; ++c) {
      const std::uint32_t m = g.start[kAabb][c + 1] - g.start[kAabb][c];
      g.aabb_start[c + 1] = g.aabb_start[c] + (m + kLanes - 1) / kLanes * kLanes;
    }
    for (auto& v : g.aabb) v.assign(g.aabb_start[cells], 0.0);
    for (int a = 0; a < 3; ++a) std::fill(g.aabb[a].begin(), g.aabb[a].end(), 1e300);
    for (std::size_t c = 0; c < cells; ++c) {
      std::uint32_t out = g.aabb_start[c];
      for (std::uint32_t j = g.start[kAabb][c]; j < g.start[kAabb][c + 1]; ++j, ++out) {
        const AabbObs& o = aabbs_[g.items[kAabb][j]];
        for (int a = 0; a < 3; ++a) {
          g.aabb[a][out] = o.center[a];
          g.aabb[3 + a][out] = o.limit[a];
        }
      }
    }
  }
}

template <class Keep>
void SimdChecker::gather_cells(const Vector3d& lo, const Vector3d& hi, Keep keep, Candidates& out,
                               int first_kind) const {
  const Grid& g = grid_;
  const int x0 = g.coord(lo.x(), 0), x1 = g.coord(hi.x(), 0);
  const int y0 = g.coord(lo.y(), 1), y1 = g.coord(hi.y(), 1);
  const int z0 = g.coord(lo.z(), 2), z1 = g.coord(hi.z(), 2);
  int n = 0;
  for (int kind = 0; kind < kKinds; ++kind) {
    out.begin[kind] = n;
    out.all[kind] = false;
    if (kind < first_kind || kind_size(kind) == 0) continue;
    if (!broad_phase_) {
      out.all[kind] = true;
      continue;
    }
    const auto& start = g.start[kind];
    const auto& items = g.items[kind];
    const auto& first = g.first[kind];
    for (int z = z0; z <= z1 && !out.all[kind]; ++z)
      for (int y = y0; y <= y1 && !out.all[kind]; ++y)
        for (int x = x0; x <= x1 && !out.all[kind]; ++x) {
          const int c = g.cell(x, y, z);
          for (std::uint32_t j = start[c]; j < start[c + 1]; ++j) {
            const std::uint32_t i = items[j];
            // Listed once: at the query cell nearest the obstacle's lowest corner.
            if (std::max(x0, first[i][0]) != x || std::max(y0, first[i][1]) != y ||
                std::max(z0, first[i][2]) != z)
              continue;
            if (!keep(cull_[kind].lo[i], cull_[kind].hi[i])) continue;
            if (n == Candidates::kCapacity) {
              out.all[kind] = true;
              break;
            }
            out.index[n++] = i;
          }
        }
    if (out.all[kind]) n = out.begin[kind];
  }
  out.begin[kKinds] = n;
}

void SimdChecker::gather(const Vector3d& lo, const Vector3d& hi, Candidates& out) const {
  gather_cells(
      lo, hi, [&](const Vector3d& l, const Vector3d& h) { return boxes_meet(l, h, lo, hi); }, out);
}

void SimdChecker::gather_segment(const Vector3d& a, const Vector3d& b, Candidates& out) const {
  const Vector3d u = b - a;
  gather_cells(
      a.cwiseMin(b), a.cwiseMax(b),
      [&](const Vector3d& l, const Vector3d& h) { return segment_meets_box(a, u, l, h); }, out);
}

// NaN-safe: "in" is written as the comparisons that hold, so a NaN coordinate is out.
bool SimdChecker::in_bounds(const Vector3d& c) const {
  const int n = robot_.dims == 2 ? 2 : 3;
  for (int i = 0; i < n; ++i)
    if (!(c[i] - extent_[i] >= bounds_.lo[i]) || !(c[i] + extent_[i] <= bounds_.hi[i]))
      return false;
  return true;
}

// Inside the bounds by more than rounding of a sample point between two such ends could undo.
bool SimdChecker::inside_by_slack(const Vector3d& c) const {
  const int n = robot_.dims == 2 ? 2 : 3;
  for (int i = 0; i < n; ++i) {
    const double s = 1e-9 + 1e-12 * (std::abs(c[i]) + extent_[i] + std::abs(bounds_.lo[i]) +
                                     std::abs(bounds_.hi[i]));
    if (!(c[i] - extent_[i] - bounds_.lo[i] > s) || !(bounds_.hi[i] - c[i] - extent_[i] > s))
      return false;
  }
  return true;
}

LaneMask SimdChecker::out_of_bounds(const P& p) const {
  LaneMask in = p.x - extent_.x() >= bounds_.lo.x() && p.x + extent_.x() <= bounds_.hi.x() &&
                p.y - extent_.y() >= bounds_.lo.y() && p.y + extent_.y() <= bounds_.hi.y();
  if (robot_.dims == 3)
    in = in && p.z - extent_.z() >= bounds_.lo.z() && p.z + extent_.z() <= bounds_.hi.z();
  return !in;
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
  if (!finite3(c) || !in_bounds(c)) return false;
  const bool cell_boxes = broad_phase_ && !aabbs_.empty();
  if (cell_boxes) {
    // The cell's axis-aligned boxes, kLanes at a time against the one centre (the kernels'
    // arithmetic, with the obstacles in the lanes instead of the centres).
    const Grid& g = grid_;
    const int cell = g.cell(g.coord(c.x(), 0), g.coord(c.y(), 1), g.coord(c.z(), 2));
    const Lanes px(c.x()), py(c.y()), pz(c.z());
    const double rr = robot_.radius * robot_.radius;
    for (std::uint32_t j = g.aabb_start[cell]; j < g.aabb_start[cell + 1]; j += kLanes) {
      auto load = [&](int a) { return Lanes(&g.aabb[a][j], stdx::element_aligned); };
      const Lanes dx = px - load(0), dy = py - load(1), dz = pz - load(2);
      const Lanes lx = load(3), ly = load(4), lz = load(5);
      const LaneMask hit =
          robot_.shape == RobotShape::Box
              ? LaneMask(kernel::vabs(dx) <= lx && kernel::vabs(dy) <= ly && kernel::vabs(dz) <= lz)
              : LaneMask(kernel::sq_excess(dx, dy, dz, lx, ly, lz) <= rr);
      if (stdx::any_of(hit)) return false;
    }
  }
  // The other kinds (all of them without the broad phase) through the candidate kernels.
  Candidates cand;
  gather_cells(
      c, c,
      [&](const Vector3d& l, const Vector3d& h) {
        return (l.array() <= c.array()).all() && (c.array() <= h.array()).all();
      },
      cand, cell_boxes ? kAabb + 1 : kAabb);
  if (cand.count() == 0 && !cand.any_all()) return true;
  return stdx::none_of(invalid(P{Lanes(c.x()), Lanes(c.y()), Lanes(c.z())}, cand, true));
}

void SimdChecker::valid_many(const double* xs, const double* ys, const double* zs, std::size_t n,
                             bool* out) const {
  // States spread over the map share few obstacles, so each is tested against its own cell,
  // the lanes running over that cell's obstacles.
  for (std::size_t i = 0; i < n; ++i) out[i] = valid(Vector3d(xs[i], ys[i], zs[i]));
}

SimdChecker::P SimdChecker::samples(const Vector3d& a, const Vector3d& b, int n, const Lanes& idx) {
  const Lanes t = n > 0 ? Lanes(idx / double(n)) : Lanes(0.0);
  P p{kernel::lerp(a.x(), b.x(), t), kernel::lerp(a.y(), b.y(), t), kernel::lerp(a.z(), b.z(), t)};
  const LaneMask at_end = idx == double(n);
  stdx::where(at_end, p.x) = b.x();
  stdx::where(at_end, p.y) = b.y();
  stdx::where(at_end, p.z) = b.z();
  return p;
}

// Sample points 0..n; lane k owns the chunk [k * stride, (k + 1) * stride) and walks it from
// its far end back towards its start.
bool SimdChecker::samples_valid(const Vector3d& a, const Vector3d& b, int n, const Candidates& cand,
                                std::uint64_t* states) const {
  const int stride = (n + kLanes) / kLanes;
  const Lanes first = kLaneIndex * double(stride) + double(stride - 1);
  for (int j = 0; j < stride; ++j) {
    const Lanes idx = kernel::vmin(first - double(j), Lanes(double(n)));
    if (states) *states += kLanes;
    if (stdx::any_of(invalid(samples(a, b, n, idx), cand, true))) return false;
  }
  return true;
}

int SimdChecker::first_invalid(const Vector3d& a, const Vector3d& b, int n, int limit,
                               const Candidates& cand, std::uint64_t* states) const {
  for (int base = 0; base <= n && base < limit; base += kLanes) {
    const Lanes idx = kernel::vmin(kLaneIndex + double(base), Lanes(double(n)));
    if (states) *states += kLanes;
    const LaneMask bad = invalid(samples(a, b, n, idx), cand, false);
    if (stdx::any_of(bad)) return base + stdx::find_first_set(bad);
  }
  return n + 1;
}

bool SimdChecker::free_without_samples(const Vector3d& a, const Vector3d& b,
                                       const Candidates& cand) const {
  return cand.count() == 0 && !cand.any_all() && inside_by_slack(a) && inside_by_slack(b);
}

bool SimdChecker::motion_valid(const Vector3d& a, const Vector3d& b, double resolution,
                               std::uint64_t* states) const {
  if (!(resolution > 0))
    throw std::invalid_argument(
        fmt::format("motion_valid: resolution = {} must be > 0", resolution));
  if (!finite3(a) || !finite3(b) || !in_bounds(a) || !in_bounds(b)) return false;
  const int n = motion_segments((b - a).norm(), resolution, "motion_valid");
  Candidates cand;
  gather_segment(a, b, cand);
  if (free_without_samples(a, b, cand)) return true;
  return samples_valid(a, b, n, cand, states);
}

int SimdChecker::valid_prefix(const Vector3d& a, const Vector3d& b, double resolution,
                              int* segments, std::uint64_t* states) const {
  if (!(resolution > 0))
    throw std::invalid_argument(
        fmt::format("valid_prefix: resolution = {} must be > 0", resolution));
  *segments = 0;
  if (!finite3(a) || !finite3(b) || !in_bounds(a)) return 0;
  const int n = motion_segments((b - a).norm(), resolution, "valid_prefix");
  *segments = n;
  Candidates cand;
  gather_segment(a, b, cand);
  if (in_bounds(b) && free_without_samples(a, b, cand)) return n + 1;
  return first_invalid(a, b, n, n + 1, cand, states);
}

// Whether two robots' boxes swept along a -> b and c -> d stay apart by more than rounding.
static bool swept_apart(const Vector3d& a, const Vector3d& b, const Vector3d& c, const Vector3d& d,
                        const Vector3d& reach) {
  const Vector3d s = slack(a.cwiseAbs() + b.cwiseAbs() + c.cwiseAbs() + d.cwiseAbs());
  return !boxes_meet(a.cwiseMin(b) - reach - s, a.cwiseMax(b) + reach + s, c.cwiseMin(d),
                     c.cwiseMax(d));
}

LaneMask SimdChecker::team_touch(std::span<const double> a, std::span<const double> b, int n,
                                 const Lanes& idx, std::uint32_t pairs) const {
  const int count = robot_.count;
  std::array<P, kMaxTeam> p;
  for (int r = 0; r < count; ++r) p[r] = samples(robot_of(a, r), robot_of(b, r), n, idx);
  LaneMask bad(false);
  for (int r = 0, bit = 0; r < count; ++r)
    for (int s = r + 1; s < count; ++s, ++bit) {
      if (!(pairs >> bit & 1)) continue;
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

// The robot pairs (bit per pair, in the order of team_touch) whose swept boxes may meet.
std::uint32_t SimdChecker::close_pairs(std::span<const double> a, std::span<const double> b) const {
  std::uint32_t pairs = 0;
  const Vector3d reach = 2 * extent_;
  for (int r = 0, bit = 0; r < robot_.count; ++r)
    for (int s = r + 1; s < robot_.count; ++s, ++bit)
      if (!swept_apart(robot_of(a, r), robot_of(b, r), robot_of(a, s), robot_of(b, s), reach))
        pairs |= 1u << bit;
  return pairs;
}

bool SimdChecker::team_apart(std::span<const double> a, std::span<const double> b, int n,
                             std::uint64_t* states) const {
  const std::uint32_t pairs = close_pairs(a, b);
  if (pairs == 0) return true;
  const int stride = (n + kLanes) / kLanes;
  const Lanes first = kLaneIndex * double(stride) + double(stride - 1);
  for (int j = 0; j < stride; ++j) {
    const Lanes idx = kernel::vmin(first - double(j), Lanes(double(n)));
    if (states) *states += kLanes;
    if (stdx::any_of(team_touch(a, b, n, idx, pairs))) return false;
  }
  return true;
}

int SimdChecker::team_first_touch(std::span<const double> a, std::span<const double> b, int n,
                                  int limit, std::uint64_t* states) const {
  const std::uint32_t pairs = close_pairs(a, b);
  if (pairs == 0) return n + 1;
  for (int base = 0; base <= n && base < limit; base += kLanes) {
    const Lanes idx = kernel::vmin(kLaneIndex + double(base), Lanes(double(n)));
    if (states) *states += kLanes;
    const LaneMask bad = team_touch(a, b, n, idx, pairs);
    if (stdx::any_of(bad)) return base + stdx::find_first_set(bad);
  }
  return n + 1;
}

void SimdChecker::team_checks(std::span<const double> a, std::span<const double> b,
                              double resolution, const char* who) const {
  check_team_size(a.size(), robot_.count);
  check_team_size(b.size(), robot_.count);
  if (!(resolution > 0))
    throw std::invalid_argument(fmt::format("{}: resolution = {} must be > 0", who, resolution));
  if (robot_.count > kMaxTeam)
    throw std::invalid_argument(
        fmt::format("scene.robot.count = {}: teams of at most {} robots", robot_.count, kMaxTeam));
}

bool SimdChecker::team_in_bounds(std::span<const double> q) const {
  if (!all_finite(q)) return false;
  for (int r = 0; r < robot_.count; ++r)
    if (!in_bounds(robot_of(q, r))) return false;
  return true;
}

bool SimdChecker::team_valid(std::span<const double> q) const {
  return team_motion_valid(q, q, 1.0);
}

bool SimdChecker::team_motion_valid(std::span<const double> a, std::span<const double> b,
                                    double resolution, std::uint64_t* states) const {
  team_checks(a, b, resolution, "team_motion_valid");
  if (!team_in_bounds(a) || !team_in_bounds(b)) return false;
  const int n = motion_segments(config_distance(a, b), resolution, "team_motion_valid");
  Candidates cand;
  for (int r = 0; r < robot_.count; ++r) {
    const Vector3d ar = robot_of(a, r), br = robot_of(b, r);
    gather_segment(ar, br, cand);
    if (free_without_samples(ar, br, cand)) continue;
    if (!samples_valid(ar, br, n, cand, states)) return false;
  }
  return team_apart(a, b, n, states);
}

int SimdChecker::team_valid_prefix(std::span<const double> a, std::span<const double> b,
                                   double resolution, int* segments, std::uint64_t* states) const {
  team_checks(a, b, resolution, "team_valid_prefix");
  *segments = 0;
  if (!team_in_bounds(a) || !all_finite(b)) return 0;
  const int n = motion_segments(config_distance(a, b), resolution, "team_valid_prefix");
  *segments = n;
  int best = team_first_touch(a, b, n, n + 1, states);
  Candidates cand;
  for (int r = 0; r < robot_.count; ++r) {
    const Vector3d ar = robot_of(a, r), br = robot_of(b, r);
    gather_segment(ar, br, cand);
    if (in_bounds(br) && free_without_samples(ar, br, cand)) continue;
    best = std::min(best, first_invalid(ar, br, n, best, cand, states));
  }
  return best;
}

}  // namespace ropras3::planner::motion
