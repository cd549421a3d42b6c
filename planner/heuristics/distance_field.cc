#include "planner/heuristics/distance_field.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "planner/moves.h"

namespace ropras3::planner::heuristics {
namespace {

// Whether p lies in some goal region; 2-D worlds test in the plane at each region's own z.
bool in_goal(const std::vector<const Region*>& goals, const Eigen::Vector3d& p, bool planar) {
  for (const Region* g : goals) {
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
  const std::size_t total = std::size_t(n_.x()) * n_.y() * n_.z();
  moves_.assign(total, -1);

  const auto goals = scene.regions_of(RegionKind::Goal);
  std::vector<Eigen::Vector3i> frontier;
  for (int z = 0; z < n_.z(); ++z)
    for (int y = 0; y < n_.y(); ++y)
      for (int x = 0; x < n_.x(); ++x) {
        const Eigen::Vector3i c(x, y, z);
        if (in_goal(goals, position(c), planar)) {
          moves_[index(c)] = 0;
          frontier.push_back(c);
        }
      }

  // BFS backwards from the goals: a node u gets d+1 when the move u -> v is valid and v has d.
  // Moves are checked in the direction the robot would travel (from u towards the goal).
  // Every node reached, by distance: the second pass (fill_valid) starts from all of them.
  std::vector<std::vector<Eigen::Vector3i>> by_distance;
  std::vector<Eigen::Vector3i> next;
  auto expand = [&](const std::vector<Eigen::Vector3i>& from, std::int32_t d,
                    const MoveValid& valid, std::vector<Eigen::Vector3i>& out) {
    for (const Eigen::Vector3i& v : from) {
      for (int m = 0; m < 2 * axes; ++m) {
        Eigen::Vector3i u = v;
        u[move_axis(Move(m))] += move_sign(Move(m));
        if ((u.array() < 0).any() || (u.array() >= n_.array()).any()) continue;
        std::int32_t& du = moves_[index(u)];
        if (du >= 0) continue;
        if (!valid(position(u), position(v))) continue;
        du = d + 1;
        out.push_back(u);
      }
    }
  };
  for (std::int32_t d = 0; !frontier.empty(); ++d) {
    next.clear();
    expand(frontier, d, move_valid, next);
    reachable_ += frontier.size();
    if (fill_valid) by_distance.push_back(frontier);
    frontier.swap(next);
  }
  if (!fill_valid) return;
  // Second pass, unit costs in order of distance: nodes the first pass reached keep their
  // distance; the rest may be reached from any of them (or from each other).
  for (std::size_t d = 0; d < by_distance.size(); ++d) {
    next.clear();
    expand(by_distance[d], std::int32_t(d), fill_valid, next);
    if (next.empty()) continue;
    reachable_ += next.size();
    if (d + 1 >= by_distance.size()) by_distance.emplace_back();
    by_distance[d + 1].insert(by_distance[d + 1].end(), next.begin(), next.end());
  }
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
