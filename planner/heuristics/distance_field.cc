#include "planner/heuristics/distance_field.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "planner/moves.h"

namespace ropras3::planner::heuristics {
namespace {

// Whether p lies in one of the regions; 2-D worlds test in the plane at each region's own z.
bool in_any(const std::vector<const Region*>& regions, const Eigen::Vector3d& p, bool planar) {
  for (const Region* g : regions) {
    Eigen::Vector3d q = p;
    if (planar) q.z() = g->center.z();
    if (g->contains(q)) return true;
  }
  return false;
}

}  // namespace

DistanceField::DistanceField(const Scene& scene, const Eigen::Vector3d& anchor,
                             const MoveValid& move_valid, const MoveValid& fill_valid) {
  step_ = scene.params.step_size;
  if (!(step_ > 0))
    throw std::invalid_argument(
        fmt::format("DistanceField: step_size must be positive, got {}", step_));
  const bool planar = scene.robot.dims == 2;
  const int axes = planar ? 2 : 3;
  constexpr double kSlack = 1e-9;
  for (int a = 0; a < 3; ++a) {
    if (a >= axes) {
      origin_[a] = anchor[a];
      n_[a] = 1;
      continue;
    }
    const double lo = scene.bounds.lo[a], hi = scene.bounds.hi[a];
    if (anchor[a] < lo - kSlack || anchor[a] > hi + kSlack)
      throw std::invalid_argument(
          fmt::format("DistanceField: anchor {} = {} lies outside the bounds [{}, {}]", "xyz"[a],
                      anchor[a], lo, hi));
    const double below = std::floor((anchor[a] - lo) / step_ + kSlack);
    const double above = std::floor((hi - anchor[a]) / step_ + kSlack);
    origin_[a] = anchor[a] - below * step_;
    n_[a] = int(below + above) + 1;
  }
  const auto goals = scene.regions_of(RegionKind::Goal);
  std::vector<std::pair<Eigen::Vector3i, std::int32_t>> seeds;
  for (int z = 0; z < n_.z(); ++z)
    for (int y = 0; y < n_.y(); ++y)
      for (int x = 0; x < n_.x(); ++x) {
        const Eigen::Vector3i c(x, y, z);
        if (in_any(goals, position(c), planar)) seeds.emplace_back(c, 0);
      }
  search(seeds, axes, move_valid, fill_valid);
}

DistanceField DistanceField::through(const Scene& scene, const std::vector<const Region*>& regions,
                                     const DistanceField& to_goal, const MoveValid& move_valid,
                                     const MoveValid& fill_valid) {
  DistanceField f;
  f.origin_ = to_goal.origin_;
  f.step_ = to_goal.step_;
  f.n_ = to_goal.n_;
  const bool planar = scene.robot.dims == 2;
  std::vector<std::pair<Eigen::Vector3i, std::int32_t>> seeds;
  for (int z = 0; z < f.n_.z(); ++z)
    for (int y = 0; y < f.n_.y(); ++y)
      for (int x = 0; x < f.n_.x(); ++x) {
        const Eigen::Vector3i c(x, y, z);
        const std::int32_t d = to_goal.moves_[to_goal.index(c)];
        if (d >= 0 && in_any(regions, f.position(c), planar)) seeds.emplace_back(c, d);
      }
  f.search(seeds, planar ? 2 : 3, move_valid, fill_valid);
  return f;
}

void DistanceField::search(const std::vector<std::pair<Eigen::Vector3i, std::int32_t>>& seeds,
                           int axes, const MoveValid& move_valid, const MoveValid& fill_valid) {
  const std::size_t total = std::size_t(n_.x()) * n_.y() * n_.z();
  moves_.assign(total, -1);
  // Nodes by tentative distance (a bucket queue: the moves cost one each, the seeds start at
  // their own distances). A node is expanded from the bucket of its final distance only.
  std::vector<std::vector<Eigen::Vector3i>> buckets;
  auto push = [&](const Eigen::Vector3i& c, std::int32_t d) {
    if (buckets.size() <= std::size_t(d)) buckets.resize(std::size_t(d) + 1);
    buckets[std::size_t(d)].push_back(c);
  };
  for (const auto& [c, d] : seeds) {
    std::int32_t& dc = moves_[index(c)];
    if (dc >= 0 && dc <= d) continue;
    dc = d;
    push(c, d);
  }
  // Backwards from the seeds: a node u gets d+1 when the move u -> v is valid and v has d.
  // Moves are checked in the direction the robot would travel (from u towards the seeds).
  // `improve`: a node already reached may get a shorter distance (first pass); otherwise only
  // nodes nothing reached yet are taken (second pass).
  auto expand = [&](const Eigen::Vector3i& v, std::int32_t d, const MoveValid& valid,
                    bool improve) {
    for (int m = 0; m < 2 * axes; ++m) {
      Eigen::Vector3i u = v;
      u[move_axis(Move(m))] += move_sign(Move(m));
      if ((u.array() < 0).any() || (u.array() >= n_.array()).any()) continue;
      std::int32_t& du = moves_[index(u)];
      if (du >= 0 && (!improve || du <= d + 1)) continue;
      if (!valid(position(u), position(v))) continue;
      du = d + 1;
      push(u, d + 1);
    }
  };
  for (std::size_t d = 0; d < buckets.size(); ++d)
    for (std::size_t i = 0; i < buckets[d].size(); ++i) {
      const Eigen::Vector3i v = buckets[d][i];
      if (moves_[index(v)] == std::int32_t(d)) expand(v, std::int32_t(d), move_valid, true);
    }
  if (fill_valid) {
    // Second pass, in order of distance: nodes the first pass reached keep their distance;
    // the rest may be reached from any of them (or from each other).
    buckets.clear();
    for (int z = 0; z < n_.z(); ++z)
      for (int y = 0; y < n_.y(); ++y)
        for (int x = 0; x < n_.x(); ++x) {
          const Eigen::Vector3i c(x, y, z);
          if (const std::int32_t d = moves_[index(c)]; d >= 0) push(c, d);
        }
    for (std::size_t d = 0; d < buckets.size(); ++d)
      for (std::size_t i = 0; i < buckets[d].size(); ++i)
        expand(buckets[d][i], std::int32_t(d), fill_valid, false);
  }
  reachable_ = std::size_t(
      std::count_if(moves_.begin(), moves_.end(), [](std::int32_t d) { return d >= 0; }));
}

Eigen::Vector3i DistanceField::cell_of(const Eigen::Vector3d& p) const {
  Eigen::Vector3i c;
  for (int a = 0; a < 3; ++a) {
    const long k = std::lround((p[a] - origin_[a]) / step_);
    c[a] = int(std::clamp<long>(k, 0, n_[a] - 1));
  }
  return c;
}

Eigen::Vector3d DistanceField::nearest_node(const Eigen::Vector3d& p) const {
  return position(cell_of(p));
}

double DistanceField::moves_to_goal(const Eigen::Vector3d& p) const {
  const std::int32_t d = moves_[index(cell_of(p))];
  return d < 0 ? std::numeric_limits<double>::infinity() : double(d);
}

}  // namespace ropras3::planner::heuristics
