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

// The tree's child boxes are tested as one vector of floats.
using FLanes = stdx::native_simd<float>;
using FMask = FLanes::mask_type;
constexpr std::int32_t kKindShift = 28;

// A float below (above) v, and a margin beyond what the float tests' rounding can move: the
// tree's boxes then hold every double box they stand for, and every segment point near it.
float float_below(double v) {
  const float f = float(v);
  return double(f) <= v ? f : std::nextafter(f, -std::numeric_limits<float>::infinity());
}
float float_above(double v) {
  const float f = float(v);
  return double(f) >= v ? f : std::nextafter(f, std::numeric_limits<float>::infinity());
}
double float_margin(double v) {
  return 1e-4 + 1e-5 * std::abs(v);
}
constexpr int kMaxTeam = 8;

const Lanes kLaneIndex([](auto i) { return double(i); });

bool finite3(const Vector3d& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

bool boxes_meet(const Vector3d& alo, const Vector3d& ahi, const Vector3d& blo,
                const Vector3d& bhi) {
  return (alo.array() <= bhi.array()).all() && (blo.array() <= ahi.array()).all();
}

Vector3d robot_of(std::span<const double> q, int r) {
  return {q[3 * r], q[3 * r + 1], q[3 * r + 2]};
}

}  // namespace

void SimdChecker::add_cull(int kind, const Vector3d& lo, const Vector3d& hi) {
  cull_[kind].lo.push_back(lo - extent_ - slack(lo));
  cull_[kind].hi.push_back(hi + extent_ + slack(hi));
}

std::size_t SimdChecker::kind_size(int kind) const {
  return cull_[kind].lo.size();
}

// Whether a robot centred inside the bounds can touch the obstacle at all. A centre in bounds
// lies in [lo + extent, hi - extent] (up to rounding, which the slack covers), and an obstacle
// the kernels report at p always has p inside its grown box: an obstacle whose grown box
// misses that region (the walls around a world, outside its bounds) never decides an answer,
// so the broad phase leaves it out. 2-D robots are not bounded along z.
bool SimdChecker::reachable(int kind, std::size_t index) const {
  const int n = robot_.dims == 2 ? 2 : 3;
  for (int i = 0; i < n; ++i) {
    const double lo = bounds_.lo[i] + extent_[i], hi = bounds_.hi[i] - extent_[i];
    const double s =
        1e-9 + 1e-12 * (std::abs(bounds_.lo[i]) + std::abs(bounds_.hi[i]) + extent_[i]);
    if (cull_[kind].hi[index][i] < lo - s || cull_[kind].lo[index][i] > hi + s) return false;
  }
  return true;
}

SimdChecker::SimdChecker(const Scene& scene, BroadPhase broad_phase)
    : robot_(scene.robot),
      bounds_(scene.bounds),
      mode_(broad_phase),
      broad_phase_(broad_phase != BroadPhase::None) {
  validate_robot(robot_);
  const bool box_robot = robot_.shape == RobotShape::Box;
  extent_ = box_robot ? robot_.half : Vector3d::Constant(robot_.radius);
  for (int i = 0; i < 3; ++i) {
    const double lo = std::abs(bounds_.lo[i]), hi = std::abs(bounds_.hi[i]);
    const double s = 1e-9 + 1e-12 * (std::max(lo, hi) + extent_[i] + lo + hi);
    inner_lo_[i] = bounds_.lo[i] + extent_[i] + 2 * s;
    inner_hi_[i] = bounds_.hi[i] - extent_[i] - 2 * s;
  }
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
  for (int k = 0; k < kKinds; ++k)
    dense_first_[k + 1] = dense_first_[k] + std::uint32_t(kind_size(k));
  if (mode_ == BroadPhase::Grid && !build_grid()) mode_ = BroadPhase::Tree;
  if (mode_ == BroadPhase::Tree) build_bvh();
  // Few axis-aligned boxes: valid() scans them all in float lanes instead of asking the tree.
  others_ = false;
  for (int k = kAabb + 1; k < kKinds; ++k) others_ = others_ || kind_size(k) > 0;
  if (mode_ == BroadPhase::Tree && !aabbs_.empty() && aabbs_.size() <= kFlatStates) {
    const std::size_t w = FLanes::size(), n = (aabbs_.size() + w - 1) / w * w;
    double scale = 1;
    for (auto& v : flat_) v.assign(n, 0.0f);
    for (int a = 0; a < 3; ++a)
      std::fill(flat_[std::size_t(a)].begin(), flat_[std::size_t(a)].end(), 1e30f);
    for (std::size_t i = 0; i < aabbs_.size(); ++i)
      for (int a = 0; a < 3 && reachable(kAabb, i); ++a) {  // else padding: never hit
        flat_[std::size_t(a)][i] = float(aabbs_[i].center[a]);
        flat_[std::size_t(3 + a)][i] = float(aabbs_[i].limit[a]);
        scale = std::max(scale, std::abs(aabbs_[i].center[a]) + aabbs_[i].limit[a]);
      }
    for (int a = 0; a < 3; ++a)
      scale = std::max({scale, std::abs(bounds_.lo[a]), std::abs(bounds_.hi[a])});
    // Rounding p, c and limit to floats, and the subtraction, move the excess by a few float
    // ulps of the scene's scale; 64 of them is ample.
    flat_margin_ = float(64 * scale * std::ldexp(1.0, -24) + 1e-6);
    first_kind_ = kAabb + 1;
  }
  build_float_batch();
}

void SimdChecker::build_float_batch() {
  FloatBatch& fb = batch_;
  fb.usable = false;
  const bool box_robot = robot_.shape == RobotShape::Box;
  if (kind_size(kCapsule) > 0) return;
  std::size_t reachable_count = 0;
  for (int k = 0; k < kKinds; ++k)
    for (std::size_t i = 0; i < kind_size(k); ++i) reachable_count += reachable(k, i);
  if (reachable_count > kBatchAll) return;
  fb.obstacles.clear();
  fb.sat.clear();
  // The largest magnitude any value of a surely-decided lane reaches: coordinates inside the
  // bounds (grown by the robot), obstacle centres and limits.
  const int dims = robot_.dims == 2 ? 2 : 3;
  double scale = 1;
  for (int a = 0; a < 3; ++a)
    scale = std::max({scale, std::abs(bounds_.lo[a]) + extent_[a] + 1,
                      std::abs(bounds_.hi[a]) + extent_[a] + 1});
  const double z_lo = bounds_.lo.z() - extent_.z() - 1, z_hi = bounds_.hi.z() + extent_.z() + 1;
  auto add = [&](const Vector3d& c, const Vector3d& l, int axis, double rho) {
    FloatObstacle o;
    for (int a = 0; a < 3; ++a) {
      o.c[std::size_t(a)] = float(c[a]);
      o.l[std::size_t(a)] = float(l[a]);
      scale = std::max(scale, std::abs(c[a]) + l[a] + rho);
    }
    o.axis = axis;
    o.rho = float(rho);
    fb.obstacles.push_back(o);
  };
  for (std::size_t i = 0; i < aabbs_.size(); ++i)
    if (reachable(kAabb, i))
      add(aabbs_[i].center, aabbs_[i].limit, -1, box_robot ? 0.0 : robot_.radius);
  for (std::size_t i = 0; i < obb_axes_.size(); ++i)
    if (reachable(kObb, i)) {  // a box robot's: the separating axes of aabb_obb_overlap
      const kernel::ObbAxes& k = obb_axes_[i];
      FloatSat t;
      std::array<Vector3d, 15> axes;
      std::array<double, 15> limits;
      for (int a = 0; a < 3; ++a) {
        axes[std::size_t(a)] = Vector3d::Unit(a);
        limits[std::size_t(a)] = k.face_a[a];
        axes[std::size_t(3 + a)] = k.rot.col(a);
        limits[std::size_t(3 + a)] = k.face_b[a];
      }
      for (int a = 0; a < 3; ++a) {
        const int a1 = (a + 1) % 3, a2 = (a + 2) % 3;
        for (int j = 0; j < 3; ++j) {
          Vector3d v = Vector3d::Zero();  // t[a2] r(a1, j) - t[a1] r(a2, j)
          v[a2] = k.rot(a1, j);
          v[a1] = -k.rot(a2, j);
          axes[std::size_t(6 + 3 * a + j)] = v;
          limits[std::size_t(6 + 3 * a + j)] = k.cross(a, j);
        }
      }
      // The largest offset p - c of a centre inside the bounds, along each axis.
      Vector3d reach;
      for (int a = 0; a < 3; ++a)
        reach[a] = a < dims ? std::max(std::abs(bounds_.hi[a] + extent_[a] - k.center[a]),
                                       std::abs(bounds_.lo[a] - extent_[a] - k.center[a]))
                            : std::max(std::abs(z_hi - k.center[a]), std::abs(z_lo - k.center[a]));
      for (int r = 0; r < 15; ++r) {
        const Vector3d& v = axes[std::size_t(r)];
        // An axis along which no such centre's projection (rounding included) reaches the
        // limit never separates: dropped.
        if (v.cwiseAbs().dot(reach) * (1 + 1e-9) < limits[std::size_t(r)]) continue;
        for (int a = 0; a < 3; ++a) t.axis[std::size_t(t.axes)][std::size_t(a)] = float(v[a]);
        t.limit[std::size_t(t.axes)] = float(limits[std::size_t(r)]);
        scale = std::max(scale, limits[std::size_t(r)]);
        ++t.axes;
      }
      for (int a = 0; a < 3; ++a) {
        t.c[std::size_t(a)] = float(k.center[a]);
        scale = std::max(scale, std::abs(k.center[a]));
      }
      fb.sat.push_back(t);
    }
  for (std::size_t i = 0; i < obbs_.size(); ++i)
    if (reachable(kObb, i)) {  // a sphere robot's
      add(obbs_[i].center, obbs_[i].half, -1, robot_.radius);
      fb.obstacles.back().rotated = true;
      for (int k = 0; k < 9; ++k) fb.obstacles.back().rot[std::size_t(k)] = float(obbs_[i].rot(k));
    }
  for (std::size_t i = 0; i < spheres_.size(); ++i)
    if (reachable(kSphere, i)) {
      const Sphere& sp = spheres_[i];
      if (box_robot)
        add(sp.center, robot_.half, -1, sp.radius);
      else
        add(sp.center, Vector3d::Zero(), -1, robot_.radius + sp.radius);
    }
  for (std::size_t i = 0; i < cylinders_.size(); ++i) {
    if (!reachable(kCylinder, i)) continue;
    const int k = cylinders_[i].aligned_axis;
    if (k < 0) return;  // a tilted cylinder (GJK for a box robot): the double rounds
    const Cylinder& c = cylinders_[i].cyl;
    if (box_robot) {
      Vector3d l = robot_.half;
      l[k] += c.half_length;
      add(c.center, l, k, c.radius);
      fb.obstacles.back().box_robot = true;
    } else {
      Vector3d l = Vector3d::Constant(c.radius);
      l[k] = c.half_length;
      add(c.center, l, k, robot_.radius);
    }
  }
  // Rounding a coordinate, a centre or a limit to float, and each float operation (the
  // subtractions, the radial square root, the sums of squares), moves an excess by a few float
  // ulps of `scale` and a sum by a few ulps of itself; 64 ulps of the scale (as the flat scan
  // takes) is ample, and the thresholds are rounded outwards from double.
  const double e = 64 * scale * std::ldexp(1.0, -24) + 1e-6;
  fb.margin = float(e);
  // A sum of squares is the squared length of the vector of max(0, g): with each g off by at
  // most e, that length is off by at most sqrt(3) e, so its square is compared with
  // (rho -/+ 2 e)^2 (the spare 0.27 e covers the sum's own rounding).
  for (FloatObstacle& o : fb.obstacles) {
    const double rho = double(o.rho);
    o.hit_below = rho > 2 * e ? float_below((rho - 2 * e) * (rho - 2 * e)) : -1.0f;
    o.miss_above = float_above((rho + 2 * e) * (rho + 2 * e));
  }
  // Bounds: a coordinate rounds to float by at most half an ulp of `scale` inside them.
  const double d = 4 * scale * std::ldexp(1.0, -24);
  for (int a = 0; a < 3; ++a) {
    const double s = inner_lo_[a] - bounds_.lo[a] - extent_[a];  // inside_by_slack's 2 slacks
    fb.in_lo[std::size_t(a)] = float_above(inner_lo_[a] + d);
    fb.in_hi[std::size_t(a)] = float_below(inner_hi_[a] - d);
    fb.out_lo[std::size_t(a)] = float_below(bounds_.lo[a] + extent_[a] - s - d);
    fb.out_hi[std::size_t(a)] = float_above(bounds_.hi[a] - extent_[a] + s + d);
  }
  const double big = std::numeric_limits<float>::max();
  fb.z_lo = dims == 2 ? float_above(z_lo) : float(-big);
  fb.z_hi = dims == 2 ? float_below(z_hi) : float(big);
  fb.usable = true;
}

void SimdChecker::build_bvh() {
  bvh_.clear();
  if (!broad_phase_) return;
  std::vector<std::uint32_t> items;  // kind << 28 | index
  for (int k = 0; k < kKinds; ++k)
    for (std::size_t i = 0; i < kind_size(k); ++i)
      if (reachable(k, i)) items.push_back(std::uint32_t(k) << kKindShift | std::uint32_t(i));
  if (items.empty()) return;
  if (items.size() >= (std::size_t(1) << kKindShift))
    throw std::invalid_argument(fmt::format("scene: {} obstacles, at most 2^28", items.size()));
  // Obstacles longer than a quarter of the scene along one of its long axes (the walls around
  // a world lie along its bounds) would stretch every node above them over the map, and every
  // query would descend there: up to kFanout - 1 of them hang from the root directly, beside
  // one subtree of the others.
  const Vector3d span = bounds_.hi - bounds_.lo;
  auto big = [&](std::uint32_t it) {
    const Vector3d ext = item_hi(it) - item_lo(it);
    for (int i = 0; i < 3; ++i)
      if (span[i] >= 0.5 * span.maxCoeff() && ext[i] > 0.25 * span[i]) return true;
    return false;
  };
  const int hoisted = std::min(
      int(std::stable_partition(items.begin(), items.end(), big) - items.begin()), kFanout - 1);
  const int n = int(items.size());
  if (hoisted == 0 || n - hoisted < 2) {
    build_node(items, 0, n);
    return;
  }
  bvh_.emplace_back();
  for (int k = 0; k < kFanout; ++k)
    set_slot(bvh_, 0, k, 0, k < hoisted ? k : 0, k < hoisted ? k + 1 : 0, items);
  set_slot(bvh_, 0, hoisted, build_node(items, hoisted, n), hoisted, n, items);
}

const Vector3d& SimdChecker::item_lo(std::uint32_t item) const {
  return cull_[item >> kKindShift].lo[item & ((1u << kKindShift) - 1)];
}
const Vector3d& SimdChecker::item_hi(std::uint32_t item) const {
  return cull_[item >> kKindShift].hi[item & ((1u << kKindShift) - 1)];
}

// Slot k of node `id`: child (an inner node > 0; 0: the obstacle items[a] when b == a + 1, an
// empty slot when b == a) with the box of items [a, b).
void SimdChecker::set_slot(std::vector<BvhNode>& nodes, int id, int k, std::int32_t child, int a,
                           int b, const std::vector<std::uint32_t>& items) const {
  Vector3d l = Vector3d::Constant(std::numeric_limits<double>::infinity()), h = -l;
  for (int i = a; i < b; ++i) {
    l = l.cwiseMin(item_lo(items[i]));
    h = h.cwiseMax(item_hi(items[i]));
  }
  if (b - a == 1) child = ~std::int32_t(items[a]);
  BvhNode& node = nodes[std::size_t(id)];
  node.child[k] = child;
  for (int ax = 0; ax < 3; ++ax) {
    const bool empty = b == a;  // its box (lo > hi) never matches
    node.lo[ax][k] =
        empty ? std::numeric_limits<float>::infinity() : float_below(l[ax] - float_margin(l[ax]));
    node.hi[ax][k] =
        empty ? -std::numeric_limits<float>::infinity() : float_above(h[ax] + float_margin(h[ax]));
  }
}

// Splits items [lo, hi) into kFanout groups (median splits of the box centres along the widest
// axis, repeated); a group of one obstacle is a leaf slot, larger groups become child nodes.
int SimdChecker::build_node(std::vector<std::uint32_t>& items, int lo, int hi) {
  const int id = int(bvh_.size());
  bvh_.emplace_back();
  auto box_lo = [&](std::uint32_t it) -> const Vector3d& { return item_lo(it); };
  auto box_hi = [&](std::uint32_t it) -> const Vector3d& { return item_hi(it); };
  auto split = [&](int a, int b) {  // the median of [a, b) along the centres' widest axis
    if (b - a < 2) return a + (b - a) / 2;
    Vector3d cmin = Vector3d::Constant(std::numeric_limits<double>::infinity()), cmax = -cmin;
    for (int i = a; i < b; ++i) {
      const Vector3d c = box_lo(items[i]) + box_hi(items[i]);
      cmin = cmin.cwiseMin(c);
      cmax = cmax.cwiseMax(c);
    }
    int axis = 0;
    (cmax - cmin).maxCoeff(&axis);
    const int mid = (a + b) / 2;
    std::nth_element(items.begin() + a, items.begin() + mid, items.begin() + b,
                     [&](std::uint32_t x, std::uint32_t y) {
                       return box_lo(x)[axis] + box_hi(x)[axis] < box_lo(y)[axis] + box_hi(y)[axis];
                     });
    return mid;
  };
  std::array<int, kFanout + 1> bound;
  bound[0] = lo;
  bound[kFanout] = hi;
  if (hi - lo <= kFanout) {
    for (int k = 1; k < kFanout; ++k) bound[k] = std::min(lo + k, hi);
  } else {
    for (int width = kFanout; width > 1; width /= 2)
      for (int k = 0; k < kFanout; k += width)
        bound[k + width / 2] = split(bound[k], bound[k + width]);
  }
  for (int k = 0; k < kFanout; ++k) {
    const int a = bound[k], b = bound[k + 1];
    set_slot(bvh_, id, k, b - a > 1 ? build_node(items, a, b) : 0, a, b, items);
  }
  return id;
}

int SimdChecker::Grid::coord(double v, int axis, double offset) const {
  // Rounding makes t a monotone function of v, and so is the clamp: a point inside a box is
  // never outside the cells of the box's corners. NaN maps to 0 (callers pass finite points).
  const double t = (v - origin[axis]) * inv[axis] + offset;
  // Branch-free clamps to [0, n - 1] (std::max(0.0, NaN) is 0).
  return int(std::min(std::max(0.0, t), double(n[axis] - 1)));
}

// Cubic cells over the bounds (one layer for 2-D robots, whose
// z is fixed); each reachable obstacle listed in every cell its grown box covers. False (the
// tree is used) when the scene has few obstacles (the tree and valid()'s flat scan measured
// faster on the mazes and Drone Tag, 4-44 boxes; the grid faster on Random3D, 100-400) or is too
// large for the grid's dedup or cell count.
bool SimdChecker::build_grid() {
  std::uint32_t items = 0;
  for (int k = 0; k < kKinds; ++k)
    for (std::size_t i = 0; i < kind_size(k); ++i) items += reachable(k, i);
  if (items < std::uint32_t(kGridMinItems) || items > std::uint32_t(kGridItems)) return false;
  const int dims = robot_.dims == 2 ? 2 : 3;
  const Vector3d span = (bounds_.hi - bounds_.lo).cwiseMax(1e-9);
  double volume = 1;
  for (int a = 0; a < dims; ++a) volume *= span[a];
  // Cells twice the side of one obstacle's share of the volume (measured on Random3D #2 and #4:
  // 0.5x and 1x are slower for motions, 3x and 4x no faster).
  const double side =
      2 * std::pow(volume / double(std::max<std::uint32_t>(items, 8)), 1.0 / double(dims));
  Grid& g = grid_;
  g.origin = bounds_.lo;
  long cells = 1;
  for (int a = 0; a < 3; ++a) {
    g.n[a] = a < dims ? std::clamp(int(std::ceil(span[a] / side)), 1, 256) : 1;
    g.inv[a] = a < dims ? double(g.n[a]) / span[a] : 0.0;
    // slack() of any point of the grid's box, in cells, rounded up generously.
    const double m = std::max(std::abs(bounds_.lo[a]), std::abs(bounds_.hi[a]));
    g.pad[a] = 2 * (1e-9 + 1e-12 * m) * g.inv[a] + 1e-9;
    cells *= g.n[a];
  }
  if (cells > kGridCells) return false;
  std::vector<std::vector<std::uint32_t>> lists(static_cast<std::size_t>(cells));
  for (int k = 0; k < kKinds; ++k)
    for (std::size_t i = 0; i < kind_size(k); ++i) {
      if (!reachable(k, i)) continue;
      const Vector3d& lo = cull_[k].lo[i];
      const Vector3d& hi = cull_[k].hi[i];
      std::array<int, 3> c0, c1;
      for (int a = 0; a < 3; ++a) {
        c0[a] = g.coord(lo[a], a);
        c1[a] = g.coord(hi[a], a);
      }
      for (int z = c0[2]; z <= c1[2]; ++z)
        for (int y = c0[1]; y <= c1[1]; ++y)
          for (int x = c0[0]; x <= c1[0]; ++x)
            lists[std::size_t(x + g.n[0] * (y + g.n[1] * z))].push_back(
                std::uint32_t(k) << kKindShift | std::uint32_t(i));
    }
  g.first.assign(std::size_t(cells) + 1, 0);
  g.blocks.clear();
  for (long c = 0; c < cells; ++c) {
    const auto& list = lists[std::size_t(c)];
    for (std::size_t at = 0; at < list.size(); at += kFanout) {
      const int id = int(g.blocks.size());
      g.blocks.emplace_back();
      const int m = int(std::min<std::size_t>(kFanout, list.size() - at));
      const std::vector<std::uint32_t> part(list.begin() + long(at), list.begin() + long(at) + m);
      for (int k = 0; k < kFanout; ++k)
        set_slot(g.blocks, id, k, 0, k < m ? k : 0, k < m ? k + 1 : 0, part);
    }
    g.first[std::size_t(c) + 1] = int(g.blocks.size());
  }
  return true;
}

// The n found obstacles (kind << kKindShift | index, in the order found), count[k] of kind k,
// listed in `out` kind by kind.
void SimdChecker::group_by_kind(const std::array<std::uint32_t, Candidates::kCapacity>& found,
                                const std::array<int, kKinds>& count, int n, Candidates& out) {
  int at = 0;
  std::array<int, kKinds> put;
  for (int k = 0; k < kKinds; ++k) {
    out.begin[k] = at;
    put[std::size_t(k)] = at;
    at += count[std::size_t(k)];
  }
  out.begin[kKinds] = at;
  for (int i = 0; i < n; ++i) {
    const std::uint32_t item = found[std::size_t(i)];
    out.index[std::size_t(put[item >> kKindShift]++)] = item & ((1u << kKindShift) - 1);
  }
}

template <class HitMask, class Keep>
bool SimdChecker::grid_collect(const Vector3d& lo, const Vector3d& hi, HitMask hit_mask, Keep keep,
                               Candidates& out, int first_kind, bool grow) const {
  for (int k = 0; k <= kKinds; ++k) out.begin[k] = 0;
  out.all.fill(false);
  const Grid& g = grid_;
  std::array<int, 3> c0, c1;
  for (int a = 0; a < 3; ++a) {
    c0[a] = g.coord(lo[a], a, grow ? -g.pad[a] : 0.0);
    c1[a] = g.coord(hi[a], a, grow ? g.pad[a] : 0.0);
  }
  // Element by element: std::array's == read the just-stored ints back as wider words, which
  // store forwarding cannot serve (a stall of every query, measured in collect_segment).
  const bool one_cell = c0[0] == c1[0] && c0[1] == c1[1] && c0[2] == c1[2];
  // Obstacles listed in several cells are kept once: a bit per obstacle, cleared as used.
  std::array<std::uint64_t, kGridItems / 64> seen;
  if (!one_cell) std::fill_n(seen.begin(), (dense_first_[kKinds] + 63) / 64, 0);
  std::array<std::uint32_t, Candidates::kCapacity> found;
  std::array<int, kKinds> count{};
  int n = 0;
  for (int z = c0[2]; z <= c1[2]; ++z)
    for (int y = c0[1]; y <= c1[1]; ++y)
      for (int x = c0[0]; x <= c1[0]; ++x) {
        const int c = x + g.n[0] * (y + g.n[1] * z);
        for (int b = g.first[std::size_t(c)]; b < g.first[std::size_t(c) + 1]; ++b) {
          const BvhNode& block = g.blocks[std::size_t(b)];
          const FMask m = hit_mask(block);
          if (stdx::none_of(m)) continue;
          // The accepted slots as bits, visited lowest first (as the slots' order).
          std::uint32_t bits = 0;
          for (int k = 0; k < kFanout; ++k) bits |= std::uint32_t(m[k]) << k;
          while (bits) {
            const int k = __builtin_ctz(bits);
            bits &= bits - 1;
            const std::uint32_t item = std::uint32_t(~block.child[std::size_t(k)]);
            const int kind = int(item >> kKindShift);
            const std::uint32_t index = item & ((1u << kKindShift) - 1);
            if (kind < first_kind) continue;
            if (!one_cell) {
              const std::uint32_t d = dense_first_[std::size_t(kind)] + index;
              std::uint64_t& w = seen[d / 64];
              if (w >> (d % 64) & 1) continue;
              w |= std::uint64_t(1) << (d % 64);
            }
            const Take take = keep(kind, index, k);
            if (take == Take::Stop) return true;
            if (take == Take::Drop) continue;
            if (n == Candidates::kCapacity) {  // too many to list: every obstacle of every kind
              for (int j = 0; j < kKinds; ++j) out.all[j] = kind_size(j) > 0;
              return false;
            }
            found[std::size_t(n++)] = item;
            ++count[std::size_t(kind)];
          }
        }
      }
  group_by_kind(found, count, n, out);
  return false;
}

template <class HitMask, class Keep>
bool SimdChecker::traverse(HitMask hit_mask, Keep keep, Candidates& out, int first_kind) const {
  for (int k = 0; k <= kKinds; ++k) out.begin[k] = 0;
  out.all.fill(false);
  if (!broad_phase_) {
    for (int k = 0; k < kKinds; ++k) out.all[k] = kind_size(k) > 0;
    return false;
  }
  if (bvh_.empty()) return false;
  // Found obstacles in traversal order, then grouped by kind (most scenes have one kind).
  std::array<std::uint32_t, Candidates::kCapacity> found;
  std::array<int, kKinds> count{};
  int n = 0;
  bool overflow = false;
  std::array<std::int32_t, 96> stack;
  int top = 0;
  stack[0] = 0;
  top = 1;
  while (top > 0 && !overflow) {
    const BvhNode& node = bvh_[std::size_t(stack[std::size_t(--top)])];
    const FMask m = hit_mask(node);
    if (stdx::none_of(m)) continue;
    std::uint32_t bits = 0;
    for (int k = 0; k < kFanout; ++k) bits |= std::uint32_t(m[k]) << k;
    while (bits) {
      const int k = __builtin_ctz(bits);
      bits &= bits - 1;
      const std::int32_t c = node.child[std::size_t(k)];
      if (c > 0) {
        if (top == int(stack.size())) {
          overflow = true;
          break;
        }
        stack[std::size_t(top++)] = c;
        continue;
      }
      const std::uint32_t item = std::uint32_t(~c);
      const int kind = int(item >> kKindShift);
      const std::uint32_t index = item & ((1u << kKindShift) - 1);
      if (kind < first_kind) continue;  // tested elsewhere (valid's flat float scan)
      const Take take = keep(kind, index, k);
      if (take == Take::Stop) return true;
      if (take == Take::Drop) continue;
      if (n == Candidates::kCapacity) {
        overflow = true;
        break;
      }
      found[std::size_t(n++)] = item;
      ++count[std::size_t(kind)];
    }
  }
  if (overflow) {  // too many to list: every obstacle of every kind
    for (int k = 0; k < kKinds; ++k) out.all[k] = kind_size(k) > 0;
    return false;
  }
  group_by_kind(found, count, n, out);
  return false;
}

namespace {
FLanes loadf(const float* v) {
  return FLanes(v, stdx::vector_aligned);
}
}  // namespace

void SimdChecker::gather(const Vector3d& lo, const Vector3d& hi, Candidates& out) const {
  gather_box(lo, hi, out, 0);
}

bool SimdChecker::gather_box(const Vector3d& lo, const Vector3d& hi, Candidates& out,
                             int first_kind, bool stop_at_first) const {
  // Rounding the query to floats moves it by far less than the tree boxes' margin.
  const std::array<float, 3> flo{float(lo.x()), float(lo.y()), float(lo.z())};
  const std::array<float, 3> fhi{float(hi.x()), float(hi.y()), float(hi.z())};
  auto hit_mask = [&](const BvhNode& node) {
    FMask m = loadf(node.lo[0].data()) <= fhi[0] && loadf(node.hi[0].data()) >= flo[0];
    for (int a = 1; a < 3; ++a)
      m = m && loadf(node.lo[std::size_t(a)].data()) <= fhi[std::size_t(a)] &&
          loadf(node.hi[std::size_t(a)].data()) >= flo[std::size_t(a)];
    return m;
  };
  auto keep = [&](int kind, std::uint32_t i, int) {
    if (!boxes_meet(cull_[kind].lo[i], cull_[kind].hi[i], lo, hi)) return Take::Drop;
    return stop_at_first ? Take::Stop : Take::Keep;
  };
  if (mode_ == BroadPhase::Grid) return grid_collect(lo, hi, hit_mask, keep, out, first_kind);
  return traverse(hit_mask, keep, out, first_kind);
}

int SimdChecker::LazySegments::get() {
  if (n < 0) n = motion_segments((b - a).norm(), resolution, who);
  return n;
}

void SimdChecker::gather_segment(const Vector3d& a, const Vector3d& b, Candidates& out) const {
  collect_segment(a, b, nullptr, out, nullptr);
}

// The candidates of the segment a-b; with `probe` (motion_valid's n segments), each obstacle
// whose grown box the segment crosses is probed as it is found (probe_one), and a hit ends the
// gathering at once: true, the motion is invalid (`out` is then incomplete). Most blocked motions
// stop at their first or second candidate, before the rest of the grid or tree is read.
bool SimdChecker::collect_segment(const Vector3d& a, const Vector3d& b, LazySegments* probe,
                                  Candidates& out, std::uint64_t* states) const {
  // The segment a + t (b - a), t in [0, 1], in floats: its start, its box, and its inverse
  // direction, 1 / float(b - a) (the slab test's parameters move by a few float ulps of the
  // scene's scale from it, far below the boxes' margin; three float divisions in place of
  // double ones: bench_motion's maze plans 3-5 % quicker). An axis whose inverse is not finite
  // (no, or a denormal, extent) is tested by the box alone.
  const Vector3d seg_lo = a.cwiseMin(b), seg_hi = a.cwiseMax(b);
  std::array<float, 3> fa, finv, flo, fhi;
  bool flat_f[3];
  for (int i = 0; i < 3; ++i) {
    fa[std::size_t(i)] = float(a[i]);
    finv[std::size_t(i)] = 1.0f / float(b[i] - a[i]);
    flat_f[i] = !std::isfinite(finv[std::size_t(i)]);
    flo[std::size_t(i)] = float(seg_lo[i]);  // rounding: far below the boxes' margin
    fhi[std::size_t(i)] = float(seg_hi[i]);
  }
  // The slab test's parameters of the last node's slots, for the probe of a slot it accepted.
  FLanes last_t0(0.0f), last_t1(1.0f);
  auto hit_mask = [&](const BvhNode& node) {
    FLanes t0(0.0f), t1(1.0f);
    const FLanes lo0 = loadf(node.lo[0].data()), hi0 = loadf(node.hi[0].data());
    FMask m = lo0 <= hi0;  // not an empty slot
    for (int i = 0; i < 3; ++i) {
      const FLanes lo = i == 0 ? lo0 : loadf(node.lo[std::size_t(i)].data());
      const FLanes hi = i == 0 ? hi0 : loadf(node.hi[std::size_t(i)].data());
      // Every axis's box test (exact in floats, the boxes rounded outwards) ...
      m = m && lo <= fhi[std::size_t(i)] && hi >= flo[std::size_t(i)];
      if (flat_f[i]) continue;
      // ... and the slab test's parameters, whose rounding the boxes' margin covers.
      const FLanes ta = (lo - fa[std::size_t(i)]) * finv[std::size_t(i)];
      const FLanes tb = (hi - fa[std::size_t(i)]) * finv[std::size_t(i)];
      t0 = stdx::max(t0, stdx::min(ta, tb));
      t1 = stdx::min(t1, stdx::max(ta, tb));
    }
    last_t0 = t0;
    last_t1 = t1;
    return FMask(m && t0 <= t1);
  };
  // The float test accepts every obstacle whose grown box the segment meets (and, within its
  // rounding margin, a few it only passes near: kept too, which costs their kernels at the
  // samples and never changes an answer). With n >= 0 each is probed first, at the sample its
  // float parameters put nearest the middle of its stretch: no exact slab test in double sits
  // on the path from a motion to its first hit.
  auto keep = [&](int kind, std::uint32_t i, int slot) {
    if (probe && probe_one(a, b, probe->get(), kind, i, double(last_t0[slot]),
                           double(last_t1[slot]), states)) {
      if (probe->hit) *probe->hit = {kind, i};
      return Take::Stop;
    }
    return Take::Keep;
  };
  // The cells of the segment's box, grown by more than a sample point's rounding can leave it.
  if (mode_ == BroadPhase::Grid) return grid_collect(seg_lo, seg_hi, hit_mask, keep, out, 0, true);
  return traverse(hit_mask, keep, out, 0);
}

// NaN-safe: "in" is written as the comparisons that hold, so a NaN coordinate is out.
bool SimdChecker::in_bounds(const Vector3d& c) const {
  const int n = robot_.dims == 2 ? 2 : 3;
  for (int i = 0; i < n; ++i)
    if (!(c[i] - extent_[i] >= bounds_.lo[i]) || !(c[i] + extent_[i] <= bounds_.hi[i]))
      return false;
  return true;
}

// Inside the bounds by more than rounding of a sample point between two such ends could undo:
// inside [inner_lo_, inner_hi_], the bounds shrunk by twice the largest such slack any centre in
// the bounds needs (1e-9 + 1e-12 (|c| + extent + |lo| + |hi|), with |c| <= max(|lo|, |hi|)).
bool SimdChecker::inside_by_slack(const Vector3d& c) const {
  const int n = robot_.dims == 2 ? 2 : 3;
  for (int i = 0; i < n; ++i)
    if (!(c[i] > inner_lo_[i]) || !(c[i] < inner_hi_[i])) return false;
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

// The flat float scan of valid(): each axis-aligned box's excess |p - c| - limit per axis in
// float lanes, classified with a margin beyond the float rounding: clearly clear, clearly
// overlapping, or too close to tell, which the exact double kernel then decides. Its answers
// are the double kernels', with twice the lanes.
bool SimdChecker::flat_aabb_hit(const Vector3d& c) const {
  const FLanes px(float(c.x())), py(float(c.y())), pz(float(c.z()));
  const float e = flat_margin_;
  const bool box_robot = robot_.shape == RobotShape::Box;
  const float r = float(robot_.radius);
  for (std::size_t j = 0; j < flat_[0].size(); j += std::size_t(FLanes::size())) {
    auto load = [&](int a) { return FLanes(&flat_[std::size_t(a)][j], stdx::element_aligned); };
    const FLanes gx = stdx::abs(px - load(0)) - load(3);
    const FLanes gy = stdx::abs(py - load(1)) - load(4);
    const FLanes gz = stdx::abs(pz - load(2)) - load(5);
    FMask surely, maybe;
    if (box_robot) {
      const FLanes g = stdx::max(gx, stdx::max(gy, gz));  // <= 0: overlapping
      surely = g < -e;
      maybe = g <= e;
    } else {
      auto sq = [](const FLanes& v) { return v * v; };
      const FLanes zero(0.0f);
      const FLanes lo =
          sq(stdx::max(zero, gx - e)) + sq(stdx::max(zero, gy - e)) + sq(stdx::max(zero, gz - e));
      const FLanes hi =
          sq(stdx::max(zero, gx + e)) + sq(stdx::max(zero, gy + e)) + sq(stdx::max(zero, gz + e));
      surely = hi < (r - e) * (r - e);
      maybe = lo <= (r + e) * (r + e);
    }
    if (stdx::any_of(surely)) return true;
    if (stdx::none_of(maybe)) continue;
    for (int k = 0; k < int(FLanes::size()); ++k) {
      if (!maybe[k] || j + std::size_t(k) >= aabbs_.size()) continue;
      const AabbObs& o = aabbs_[j + std::size_t(k)];
      const bool hit = box_robot ? kernel::vabs(c.x() - o.center.x()) <= o.limit.x() &&
                                       kernel::vabs(c.y() - o.center.y()) <= o.limit.y() &&
                                       kernel::vabs(c.z() - o.center.z()) <= o.limit.z()
                                 : kernel::sq_excess(c.x() - o.center.x(), c.y() - o.center.y(),
                                                     c.z() - o.center.z(),
                                                     o.limit) <= robot_.radius * robot_.radius;
      if (hit) return true;
    }
  }
  return false;
}

bool SimdChecker::valid(const Vector3d& c) const {
  if (!finite3(c) || !in_bounds(c)) return false;
  if (first_kind_ > kAabb) {
    if (flat_aabb_hit(c)) return false;
    if (!others_) return true;  // no obstacle of another kind
  }
  Candidates cand;
  gather_box(c, c, cand, first_kind_);
  if (cand.count() == 0 && !cand.any_all()) return true;
  return stdx::none_of(invalid(P{Lanes(c.x()), Lanes(c.y()), Lanes(c.z())}, cand, true));
}

// kLanes states a round, one per lane: the obstacles that may touch any of them (all of them in
// a scene of at most kBatchAll, else the broad phase's answer for the box around the round's
// states) tested against every lane at once, with the kernels motions use. A round whose box
// would meet more than kBatchPerState obstacles for each of its states (states spread over a
// crowded map) takes valid() state by state instead, which then beats testing them all.
void SimdChecker::valid_many(const double* xs, const double* ys, const double* zs, std::size_t n,
                             bool* out) const {
  if (batch_.usable && broad_phase_) return valid_many_float(xs, ys, zs, n, out);
  const bool test_all = !broad_phase_ || std::size_t(dense_first_[kKinds]) <= kBatchAll;
  Candidates cand;
  if (test_all)
    for (int k = 0; k < kKinds; ++k) cand.all[std::size_t(k)] = kind_size(k) > 0;
  const int dims = robot_.dims == 2 ? 2 : 3;
  const Lanes inf(std::numeric_limits<double>::infinity());
  for (std::size_t at = 0; at < n; at += std::size_t(kLanes)) {
    const int m = int(std::min<std::size_t>(std::size_t(kLanes), n - at));
    P p;
    if (m == kLanes) {
      p = {Lanes(xs + at, stdx::element_aligned), Lanes(ys + at, stdx::element_aligned),
           Lanes(zs + at, stdx::element_aligned)};
    } else {  // the last round: the spare lanes repeat its first state
      for (int l = 0; l < kLanes; ++l) {
        const std::size_t i = at + std::size_t(l < m ? l : 0);
        p.x[l] = xs[i];
        p.y[l] = ys[i];
        p.z[l] = zs[i];
      }
    }
    // Non-finite lanes are invalid; they are tested at a finite point instead.
    const LaneMask finite = stdx::isfinite(p.x) && stdx::isfinite(p.y) && stdx::isfinite(p.z);
    stdx::where(!finite, p.x) = bounds_.lo.x();
    stdx::where(!finite, p.y) = bounds_.lo.y();
    stdx::where(!finite, p.z) = bounds_.lo.z();
    if (test_all) {
      const LaneMask bad = !finite || invalid(p, cand, false);
      for (int l = 0; l < m; ++l) out[at + std::size_t(l)] = !bad[l];
      continue;
    }
    LaneMask bad = !finite || out_of_bounds(p);
    if (!stdx::all_of(bad)) {
      // The box of the round's live states, and the obstacles it can expect were they spread
      // evenly over the bounds: too many, and each state takes its own query.
      alignas(64) std::array<double, kLanes> bx, by, bz;
      kernel::select(bad, inf, p.x).copy_to(bx.data(), stdx::vector_aligned);
      kernel::select(bad, inf, p.y).copy_to(by.data(), stdx::vector_aligned);
      kernel::select(bad, inf, p.z).copy_to(bz.data(), stdx::vector_aligned);
      Vector3d lo = Vector3d::Constant(inf[0]), hi = -lo;
      for (int l = 0; l < kLanes; ++l) {
        if (bx[std::size_t(l)] == inf[0]) continue;
        const Vector3d c(bx[std::size_t(l)], by[std::size_t(l)], bz[std::size_t(l)]);
        lo = lo.cwiseMin(c);
        hi = hi.cwiseMax(c);
      }
      const int live = kLanes - stdx::popcount(bad);
      double share = 1;
      for (int a = 0; a < dims; ++a)
        share *= (hi[a] - lo[a] + 2 * extent_[a]) / std::max(bounds_.hi[a] - bounds_.lo[a], 1e-9);
      bool one_by_one = share * double(dense_first_[kKinds]) > double(kBatchPerState * live);
      if (!one_by_one) {
        gather_box(lo, hi, cand, 0);
        one_by_one = cand.any_all() || cand.count() > kBatchPerState * live;
      }
      if (one_by_one) {
        for (int l = 0; l < m; ++l) {
          const std::size_t i = at + std::size_t(l);
          out[i] = valid(Vector3d(xs[i], ys[i], zs[i]));
        }
        continue;
      }
      if (cand.count() > 0) bad = bad || invalid(p, cand, false);
    }
    for (int l = 0; l < m; ++l) out[at + std::size_t(l)] = !bad[l];
  }
}

// FLanes::size() states a round, classified in floats (see FloatBatch); the lanes too close to
// tell are decided by valid(), one by one.
void SimdChecker::valid_many_float(const double* xs, const double* ys, const double* zs,
                                   std::size_t n, bool* out) const {
  constexpr int W = int(FLanes::size());
  const FloatBatch& fb = batch_;
  const int dims = robot_.dims == 2 ? 2 : 3;
  const float e = fb.margin;
  const FLanes zero(0.0f);
  auto sq = [](const FLanes& v) { return v * v; };
  // The states rounded to floats a chunk at a time, before any round reads them: a vector
  // loaded right after the two half-width stores that wrote it would stall store forwarding.
  constexpr std::size_t kChunk = 256;
  alignas(64) std::array<std::array<float, kChunk>, 3> f;
  for (std::size_t at = 0; at < n; at += std::size_t(W)) {
    const std::size_t in_chunk = at % kChunk;
    if (in_chunk == 0) {
      const std::size_t c = std::min(kChunk, n - at), whole = c / std::size_t(kLanes) * kLanes;
      for (std::size_t j = 0; j < whole; j += std::size_t(kLanes)) {
        kernel::round_to_floats(xs + at + j, &f[0][j]);
        kernel::round_to_floats(ys + at + j, &f[1][j]);
        kernel::round_to_floats(zs + at + j, &f[2][j]);
      }
      // The rest, and spare lanes of the last round repeating the chunk's first state.
      for (std::size_t j = whole; j < (c + W - 1) / W * W; ++j) {
        const std::size_t i = at + (j < c ? j : 0);
        f[0][j] = float(xs[i]);
        f[1][j] = float(ys[i]);
        f[2][j] = float(zs[i]);
      }
    }
    const int m = int(std::min<std::size_t>(std::size_t(W), n - at));
    const std::array<FLanes, 3> p{loadf(&f[0][in_chunk]), loadf(&f[1][in_chunk]),
                                  loadf(&f[2][in_chunk])};
    // Written as the comparisons that hold, so that NaN is never surely in, always surely out
    // (a 2-D robot's z, unbounded, is left to valid() beyond the floats' trusted range).
    FMask in = p[2] >= fb.z_lo && p[2] <= fb.z_hi, inside_out = p[0] >= fb.out_lo[0];
    for (int a = 0; a < dims; ++a) {
      in = in && p[std::size_t(a)] >= fb.in_lo[std::size_t(a)] &&
           p[std::size_t(a)] <= fb.in_hi[std::size_t(a)];
      inside_out = inside_out && p[std::size_t(a)] >= fb.out_lo[std::size_t(a)] &&
                   p[std::size_t(a)] <= fb.out_hi[std::size_t(a)];
    }
    // Obstacles decide only lanes whose coordinates are all within the margin's scale.
    const FMask trusted = inside_out && p[2] >= fb.z_lo && p[2] <= fb.z_hi;
    FMask bad = !inside_out, unsure = inside_out && !in;
    for (const FloatObstacle& o : fb.obstacles) {
      if (stdx::all_of(bad)) break;
      std::array<FLanes, 3> g{zero, zero, zero};
      if (o.rotated) {  // the offset in the box's frame (a rotation: entries at most 1)
        const FLanes dx = p[0] - o.c[0], dy = p[1] - o.c[1], dz = p[2] - o.c[2];
        for (int a = 0; a < 3; ++a) {
          const float* col = &o.rot[std::size_t(3 * a)];
          g[std::size_t(a)] =
              stdx::abs(FLanes(dx * col[0] + dy * col[1] + dz * col[2])) - o.l[std::size_t(a)];
        }
      } else {
        for (int a = 0; a < 3; ++a)
          g[std::size_t(a)] =
              stdx::abs(p[std::size_t(a)] - o.c[std::size_t(a)]) - o.l[std::size_t(a)];
      }
      if (o.box_robot) {  // a cylinder against a box robot: axially apart, or radially
        const FLanes& axial = g[std::size_t(o.axis)];
        const int i = (o.axis + 1) % 3, j = (o.axis + 2) % 3;
        const FLanes radial =
            sq(stdx::max(zero, g[std::size_t(i)])) + sq(stdx::max(zero, g[std::size_t(j)]));
        const FMask surely = axial < -e && radial < o.hit_below;
        bad = bad || (surely && trusted);
        unsure = unsure || (axial <= e && radial <= o.miss_above && !surely);
        continue;
      }
      if (o.axis >= 0) {  // a cylinder: its radial excess in place of the other two axes
        const int i = (o.axis + 1) % 3, j = (o.axis + 2) % 3;
        const FLanes di = p[std::size_t(i)] - o.c[std::size_t(i)];
        const FLanes dj = p[std::size_t(j)] - o.c[std::size_t(j)];
        g[std::size_t(i)] = kernel::vsqrt(FLanes(di * di + dj * dj)) - o.l[std::size_t(i)];
        g[std::size_t(j)] = zero;
      }
      FMask surely, maybe;
      if (o.rho == 0) {  // a box robot against a box
        const FLanes worst = stdx::max(g[0], stdx::max(g[1], g[2]));
        surely = worst < -e;
        maybe = worst <= e;
      } else {
        const FLanes d2 =
            sq(stdx::max(zero, g[0])) + sq(stdx::max(zero, g[1])) + sq(stdx::max(zero, g[2]));
        surely = d2 < o.hit_below;
        maybe = d2 <= o.miss_above;
      }
      bad = bad || (surely && trusted);
      unsure = unsure || (maybe && !surely);
    }
    for (const FloatSat& t : fb.sat) {
      if (stdx::all_of(bad)) break;
      const FLanes dx = p[0] - t.c[0], dy = p[1] - t.c[1], dz = p[2] - t.c[2];
      FMask apart(false), overlap(true);
      for (int r = 0; r < t.axes; ++r) {
        const auto& ax = t.axis[std::size_t(r)];
        const FLanes v = stdx::abs(FLanes(dx * ax[0] + dy * ax[1] + dz * ax[2]));
        apart = apart || v > t.limit[std::size_t(r)] + e;
        overlap = overlap && v < t.limit[std::size_t(r)] - e;
      }
      bad = bad || (overlap && trusted);
      unsure = unsure || (!apart && !overlap);
    }
    if (m == W)
      kernel::store_flags(!bad, reinterpret_cast<unsigned char*>(out + at));
    else
      for (int l = 0; l < m; ++l) out[at + std::size_t(l)] = !bad[l];
    FMask ask = unsure && !bad;  // the lanes too close to tell
    while (stdx::any_of(ask)) {
      const int l = stdx::find_first_set(ask);
      ask[l] = false;
      const std::size_t i = at + std::size_t(l);
      if (l < m) out[i] = valid(Vector3d(xs[i], ys[i], zs[i]));
    }
  }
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

// Most candidates a segment crosses are hit: the sample nearest the middle of the segment's
// stretch inside each candidate's grown box is tested first, exactly as the lanes test it (same
// sample point, the same kernel in double: kernels.h), so a hit found here is the scalar
// checker's too.
bool SimdChecker::probe_one(const Vector3d& a, const Vector3d& b, int n, int kind, std::uint32_t i,
                            double t0, double t1, std::uint64_t* states) const {
  const double mid = 0.5 * (std::max(t0, 0.0) + std::min(t1, 1.0));
  const int k = std::clamp(int(mid * n + 0.5), 0, n);  // any sample would do: the nearest
  kernel::P3<double> p{b.x(), b.y(), b.z()};
  if (k < n) {
    const double t = n > 0 ? double(k) / double(n) : 0.0;
    p = {kernel::lerp(a.x(), b.x(), t), kernel::lerp(a.y(), b.y(), t),
         kernel::lerp(a.z(), b.z(), t)};
  }
  if (states) ++*states;
  const bool box = robot_.shape == RobotShape::Box;
  const double rr = robot_.radius * robot_.radius;
  switch (kind) {
    case kAabb: {
      const AabbObs& o = aabbs_[i];
      return box ? kernel::vabs(p.x - o.center.x()) <= o.limit.x() &&
                       kernel::vabs(p.y - o.center.y()) <= o.limit.y() &&
                       kernel::vabs(p.z - o.center.z()) <= o.limit.z()
                 : kernel::sq_excess(p.x - o.center.x(), p.y - o.center.y(), p.z - o.center.z(),
                                     o.limit) <= rr;
    }
    case kObb:
      return box ? bool(kernel::aabb_obb_overlap(p, obb_axes_[i]))
                 : kernel::sq_dist_point_obb(p, obbs_[i].center, obbs_[i].rot, obbs_[i].half) <= rr;
    case kSphere: {
      const Sphere& sp = spheres_[i];
      if (box)
        return kernel::sq_excess(sp.center.x() - p.x, sp.center.y() - p.y, sp.center.z() - p.z,
                                 robot_.half) <= sp.radius * sp.radius;
      const double r = robot_.radius + sp.radius;
      const double dx = p.x - sp.center.x(), dy = p.y - sp.center.y(), dz = p.z - sp.center.z();
      return dx * dx + dy * dy + dz * dz <= r * r;
    }
    case kCapsule: {
      const Capsule& c = capsules_[i];
      if (box)
        return kernel::sq_dist_segment_aabb(c.p0, c.p1, p, robot_.half) <= c.radius * c.radius;
      const double r = robot_.radius + c.radius;
      return kernel::sq_dist_point_segment(p, c.p0, c.p1) <= r * r;
    }
    default: {
      const Cylinder& c = cylinders_[i].cyl;
      if (!box)
        return kernel::sq_dist_point_cylinder(p, c.center, c.axis, c.half_length, c.radius) <= rr;
      const int axis = cylinders_[i].aligned_axis;
      if (axis >= 0)
        return kernel::aabb_aligned_cylinder_overlap(p, robot_.half, c.center, axis, c.half_length,
                                                     c.radius);
      return aabb_overlaps_cylinder_gjk(Vector3d(p.x, p.y, p.z), robot_.half, c);
    }
  }
}

bool SimdChecker::witness_blocks(const Vector3d& a, const Vector3d& b, double resolution,
                                 const Witness& w, std::uint64_t* states) const {
  if (!finite3(a) || !finite3(b)) return false;
  LazySegments n{a, b, resolution, "motion_valid"};
  return witness_hits(a, b, n, w, states);
}

// (This and motion_valid_checked are inlined into their callers: as calls, bench_motion's maze
// plans measured 4-5 % slower than with the one witness before them.)
[[gnu::always_inline]] inline bool SimdChecker::witness_hits(const Vector3d& a, const Vector3d& b,
                                                             LazySegments& n, const Witness& w,
                                                             std::uint64_t* states) const {
  if (w.kind < 0 || w.kind >= kKinds || w.index >= kind_size(w.kind))
    return false;  // no witness, or one of another checker's obstacles
  // The segment's parameters inside the obstacle's grown box (a slab test in double, with one
  // division an axis): they only choose the sample probed, whose verdict is the kernel's, so
  // their rounding changes no answer. (t0 and t1 stay finite: a NaN of 0 * inf loses every
  // max and min below, as their second argument.)
  const Vector3d& lo = cull_[std::size_t(w.kind)].lo[w.index];
  const Vector3d& hi = cull_[std::size_t(w.kind)].hi[w.index];
  double t0 = 0, t1 = 1;
  for (int i = 0; i < 3; ++i) {
    const double d = b[i] - a[i];
    if (d == 0) {
      if (!(a[i] >= lo[i] && a[i] <= hi[i])) return false;
      continue;
    }
    const double inv = 1 / d;
    const double ta = (lo[i] - a[i]) * inv, tb = (hi[i] - a[i]) * inv;
    t0 = std::max(t0, std::min(ta, tb));
    t1 = std::min(t1, std::max(ta, tb));
  }
  if (!(t0 <= t1)) return false;
  return probe_one(a, b, n.get(), w.kind, w.index, t0, t1, states);
}

bool SimdChecker::motion_valid(const Vector3d& a, const Vector3d& b, double resolution,
                               std::uint64_t* states, Witness* blocked) const {
  if (!(resolution > 0))
    throw std::invalid_argument(
        fmt::format("motion_valid: resolution = {} must be > 0", resolution));
  if (!finite3(a) || !finite3(b) || !in_bounds(a) || !in_bounds(b)) return false;
  LazySegments n{a, b, resolution, "motion_valid"};
  n.hit = blocked;
  return motion_valid_checked(a, b, n, states);
}

bool SimdChecker::motion_valid_recent(const Vector3d& a, const Vector3d& b, double resolution,
                                      std::span<Witness> recent, std::uint64_t* states,
                                      int segments) const {
  if (!(resolution > 0))
    throw std::invalid_argument(
        fmt::format("motion_valid: resolution = {} must be > 0", resolution));
  if (!finite3(a) || !finite3(b)) return false;
  LazySegments n{a, b, resolution, "motion_valid"};
  if (segments >= 0) n.n = segments;
  // Before the bounds: a witness's hit is an invalid sample wherever the ends lie.
  for (std::size_t k = 0; k < recent.size(); ++k)
    if (witness_hits(a, b, n, recent[k], states)) {
      std::rotate(recent.begin(), recent.begin() + k, recent.begin() + k + 1);
      return false;
    }
  if (!in_bounds(a) || !in_bounds(b)) return false;
  Witness hit;
  n.hit = &hit;
  if (motion_valid_checked(a, b, n, states)) return true;
  if (hit.kind >= 0 && !recent.empty()) {  // first, the others after it (the last dropped)
    auto same = [&](const Witness& w) { return w.kind == hit.kind && w.index == hit.index; };
    auto at = std::find_if(recent.begin(), recent.end() - 1, same);
    std::move_backward(recent.begin(), at, at + 1);
    recent[0] = hit;
  }
  return false;
}

[[gnu::always_inline]] inline bool SimdChecker::motion_valid_checked(const Vector3d& a,
                                                                     const Vector3d& b,
                                                                     LazySegments& n,
                                                                     std::uint64_t* states) const {
  // A motion of more than 2^30 samples is refused at once, as when n came first: only a motion
  // this long in resolutions may be one (the bound is 2^60 squared samples, less a margin far
  // above rounding), so only these compute n before the broad phase.
  if (!((b - a).squaredNorm() < 0x1p60 * (1 - 1e-6) * (n.resolution * n.resolution))) n.get();
  Candidates cand;
  if (collect_segment(a, b, &n, cand, states)) return false;  // a probe hit
  if (free_without_samples(a, b, cand)) return true;
  return samples_valid(a, b, n.get(), cand, states);
}

bool SimdChecker::box_clear(const Vector3d& lo, const Vector3d& hi) const {
  if (!finite3(lo) || !finite3(hi) || !inside_by_slack(lo) || !inside_by_slack(hi)) return false;
  if (!broad_phase_) return false;  // nothing is known without looking at every obstacle
  // A sample point between two points of the box may round out of it by far less than this.
  const Vector3d s = slack(lo.cwiseAbs().cwiseMax(hi.cwiseAbs()));
  Candidates cand;
  return !gather_box(lo - s, hi + s, cand, 0, true) && !cand.any_all();
}

int SimdChecker::chain_valid_prefix(std::span<const Vector3d> points, double resolution) const {
  if (!(resolution > 0))
    throw std::invalid_argument(
        fmt::format("chain_valid_prefix: resolution = {} must be > 0", resolution));
  const int motions = int(points.size()) - 1;
  if (motions <= 0) return 0;
  Vector3d lo = points[0], hi = points[0];
  for (const Vector3d& p : points) {
    if (!finite3(p)) break;  // the motions up to it are still checked below
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // Every obstacle that may touch a robot anywhere in the chain's box, grown by more than a
  // sample point's rounding can leave it: a superset of each motion's own candidates, so the
  // samples' verdicts are motion_valid's.
  const Vector3d s = 2 * slack(lo.cwiseAbs().cwiseMax(hi.cwiseAbs()));
  Candidates cand;
  gather(lo - s, hi + s, cand);
  for (int i = 0; i < motions; ++i) {
    const Vector3d& a = points[std::size_t(i)];
    const Vector3d& b = points[std::size_t(i) + 1];
    if (!finite3(a) || !finite3(b) || !in_bounds(a) || !in_bounds(b)) return i;
    if (free_without_samples(a, b, cand)) continue;
    const int n = motion_segments((b - a).norm(), resolution, "chain_valid_prefix");
    if (!samples_valid(a, b, n, cand, nullptr)) return i;
  }
  return motions;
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
    LazySegments joint{ar, br, resolution, "team_motion_valid", n};   // the team's n
    if (collect_segment(ar, br, &joint, cand, states)) return false;  // a probe hit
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
