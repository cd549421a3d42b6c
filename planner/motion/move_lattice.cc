#include "planner/motion/move_lattice.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace ropras3::planner::motion {

MoveLattice::MoveLattice(const SimdChecker& checker, const Scene& scene, double resolution)
    : checker_(&checker),
      resolution_(resolution),
      dims_(scene.robot.dims == 2 ? 2 : 3),
      step_(scene.params.step_size),
      fixed_z_(scene.robot.fixed_z) {
  if (!(step_ > 0) || !(resolution > 0)) return;
  const Robot& r = scene.robot;
  const Eigen::Vector3d ext =
      r.shape == RobotShape::Box ? r.half : Eigen::Vector3d::Constant(r.radius);
  const Eigen::Vector3d lo = scene.bounds.lo + ext, hi = scene.bounds.hi - ext;
  const auto spawns = scene.regions_of(RegionKind::Spawn);
  const Eigen::Vector3d anchor = spawns.empty() ? lo : spawns.front()->center;
  double count = 1;
  for (int a = 0; a < dims_; ++a) {
    // Lattice lines anchor + k step inside [lo, hi].
    const double k0 = std::ceil((lo[a] - anchor[a]) / step_ - 1e-9);
    const double k1 = std::floor((hi[a] - anchor[a]) / step_ + 1e-9);
    if (!(k1 >= k0)) return;
    origin_[a] = anchor[a] + k0 * step_;
    n_[a] = int(std::min(k1 - k0 + 1, double(kMaxNodes) + 1));
    count *= n_[a];
  }
  if (dims_ == 2) origin_.z() = fixed_z_;
  if (count > double(kMaxNodes)) return;
  const int total = int(count);
  // The nodes' states a chunk at a time: in order they are rows of neighbours, which the
  // checker's batches take a round of lanes at a time.
  std::unique_ptr<bool[]> free(new bool[std::size_t(total)]);
  {
    constexpr int kChunk = 1024;
    std::vector<double> xyz(3 * kChunk);  // a chunk's x, then its y, then its z
    for (int v0 = 0; v0 < total; v0 += kChunk) {
      const int n = std::min(kChunk, total - v0);
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d p = position(v0 + i);
        for (int a = 0; a < 3; ++a) xyz[std::size_t(a * kChunk + i)] = p[a];
      }
      checker.valid_many(xyz.data(), xyz.data() + kChunk, xyz.data() + 2 * kChunk, std::size_t(n),
                         free.get() + v0);
    }
  }
  moves_.assign(std::size_t(total), 0);
  for (int v = 0; v < total; ++v) {
    if (!free[std::size_t(v)]) continue;
    const std::array<int, 3> c = coords(v);
    for (int a = 0; a < dims_; ++a) {
      if (c[a] + 1 >= n_[a]) continue;
      std::array<int, 3> d = c;
      ++d[a];
      const int w = index(d);
      if (!free[std::size_t(w)] || !checker.motion_valid(position(v), position(w), resolution))
        continue;
      moves_[std::size_t(v)] |= std::uint8_t(1u << (2 * a + 1));
      moves_[std::size_t(w)] |= std::uint8_t(1u << (2 * a));
    }
  }
  comp_.assign(std::size_t(total), -1);
  std::vector<int> queue;
  for (int v = 0; v < total; ++v) {
    if (!free[std::size_t(v)] || comp_[std::size_t(v)] >= 0) continue;
    const int id = components_++;
    queue.assign(1, v);
    comp_[std::size_t(v)] = id;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const int u = queue[q];
      const std::array<int, 3> c = coords(u);
      for (int bit = 0; bit < 2 * dims_; ++bit) {
        if (!(moves_[std::size_t(u)] >> bit & 1)) continue;
        std::array<int, 3> d = c;
        d[bit / 2] += bit % 2 ? 1 : -1;
        const int w = index(d);
        if (comp_[std::size_t(w)] < 0) {
          comp_[std::size_t(w)] = id;
          queue.push_back(w);
        }
      }
    }
    free_nodes_ += int(queue.size());
  }
}

std::array<int, 3> MoveLattice::coords(int node) const {
  return {node % n_[0], node / n_[0] % n_[1], node / (n_[0] * n_[1])};
}

Eigen::Vector3d MoveLattice::position(int node) const {
  const std::array<int, 3> c = coords(node);
  Eigen::Vector3d p = origin_;
  for (int a = 0; a < dims_; ++a) p[a] += step_ * c[a];
  return p;
}

bool MoveLattice::cell_of(const Eigen::Vector3d& p, std::array<int, 3>& base) const {
  base = {0, 0, 0};
  for (int a = 0; a < dims_; ++a) {
    const double f = (p[a] - origin_[a]) / step_;
    if (!(f > -1 && f < n_[a])) return false;  // off the lattice (or NaN)
    base[a] = int(std::floor(f));
  }
  return true;
}

int MoveLattice::corners_in_grid(const std::array<int, 3>& base, std::array<int, 8>& out) const {
  int found = 0;
  for (int corner = 0; corner < (1 << dims_); ++corner) {
    std::array<int, 3> c = base;
    bool inside = true;
    for (int a = 0; a < dims_; ++a) {
      c[a] += corner >> a & 1;
      inside = inside && c[a] >= 0 && c[a] < n_[a];
    }
    if (inside) out[std::size_t(found++)] = index(c);
  }
  return found;
}

int MoveLattice::corner_component(const Eigen::Vector3d& p) const {
  std::array<int, 3> base;
  if (!usable() || !cell_of(p, base)) return -1;
  std::array<int, 8> corners;
  const int n = corners_in_grid(base, corners);
  int comp = -1;
  for (int i = 0; i < n; ++i) {
    const int k = comp_[std::size_t(corners[std::size_t(i)])];
    if (k < 0) continue;
    if (comp >= 0 && k != comp) return -1;
    comp = k;
  }
  return comp;
}

int MoveLattice::attach(const Eigen::Vector3d& p, std::array<int, 8>& out) const {
  std::array<int, 3> base;
  if (!usable() || !cell_of(p, base)) return 0;
  std::array<int, 8> corners;
  const int n = corners_in_grid(base, corners);
  int found = 0;
  for (int i = 0; i < n; ++i) {
    const int v = corners[std::size_t(i)];
    if (comp_[std::size_t(v)] < 0) continue;
    // A corner p already sits on needs no motion (and duplicates are skipped).
    if (std::find(out.begin(), out.begin() + found, v) != out.begin() + found) continue;
    if ((position(v) - p).squaredNorm() > 0 && !checker_->motion_valid(p, position(v), resolution_))
      continue;
    out[std::size_t(found++)] = v;
  }
  return found;
}

bool MoveLattice::connected(std::span<const int> a, std::span<const int> b) const {
  for (int u : a)
    for (int v : b)
      if (component(u) == component(v)) return true;
  return false;
}

bool MoveLattice::shortest(std::span<const int> from, std::span<const int> to, Scratch& s,
                           std::vector<int>& path) const {
  path.clear();
  if (!usable() || from.empty() || to.empty() || !connected(from, to)) return false;
  const std::size_t total = comp_.size();
  if (s.seen.size() != total) {
    s.seen.assign(total, 0);
    s.parent.resize(total);
    s.epoch = 0;
  }
  if (++s.epoch == 0) {  // wrapped: clear once every 2^32 queries
    std::fill(s.seen.begin(), s.seen.end(), 0);
    s.epoch = 1;
  }
  s.queue.clear();
  for (int v : from) {
    if (s.seen[std::size_t(v)] == s.epoch) continue;
    s.seen[std::size_t(v)] = s.epoch;
    s.parent[std::size_t(v)] = -1;
    s.queue.push_back(v);
  }
  for (std::size_t q = 0; q < s.queue.size(); ++q) {
    const int u = s.queue[q];
    if (std::find(to.begin(), to.end(), u) != to.end()) {
      for (int v = u; v >= 0; v = s.parent[std::size_t(v)]) path.push_back(v);
      std::reverse(path.begin(), path.end());
      return true;
    }
    const std::array<int, 3> c = coords(u);
    for (int bit = 0; bit < 2 * dims_; ++bit) {
      if (!(moves_[std::size_t(u)] >> bit & 1)) continue;
      std::array<int, 3> d = c;
      d[bit / 2] += bit % 2 ? 1 : -1;
      const int w = index(d);
      if (s.seen[std::size_t(w)] == s.epoch) continue;
      s.seen[std::size_t(w)] = s.epoch;
      s.parent[std::size_t(w)] = u;
      s.queue.push_back(w);
    }
  }
  return false;
}

}  // namespace ropras3::planner::motion
