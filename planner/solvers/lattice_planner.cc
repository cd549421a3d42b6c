#include "planner/solvers/lattice_planner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

namespace ropras3::planner::solvers {
namespace {

struct CellHash {
  std::size_t operator()(const Eigen::Vector3i& c) const {
    return std::size_t(c.x()) * 73856093u ^ std::size_t(c.y()) * 19349663u ^
           std::size_t(c.z()) * 83492791u;
  }
};
struct CellEq {
  bool operator()(const Eigen::Vector3i& a, const Eigen::Vector3i& b) const { return a == b; }
};

}  // namespace

PlanFn lattice_plan_fn(const Scene& scene, pomdp::FreeSpace free, std::size_t max_nodes) {
  const double step = scene.params.step_size;
  const int nmoves = 2 * scene.robot.dims;
  const Bounds bounds = scene.bounds;
  return [=](const Eigen::Vector3d& start, const Eigen::Vector3d& goal, Rng& rng,
             int max_steps) -> SbmpResult {
    SbmpResult out;
    out.action.robots = 1;
    auto pos = [&](const Eigen::Vector3i& c) -> Eigen::Vector3d {
      return start + step * c.cast<double>();
    };
    auto at_goal = [&](const Eigen::Vector3i& c) {
      return ((pos(c) - goal).array().abs() <= 0.5 * step + 1e-9).head(nmoves / 2).all();
    };
    std::size_t cap = max_nodes;
    if (cap == 0) {
      const Eigen::Vector3d ext = (bounds.hi - bounds.lo) / step;
      cap = std::size_t((ext.x() + 2) * (ext.y() + 2) * (nmoves == 6 ? ext.z() + 2 : 1));
    }
    std::unordered_map<Eigen::Vector3i, std::pair<Eigen::Vector3i, Move>, CellHash, CellEq> parent;
    std::vector<Eigen::Vector3i> frontier{Eigen::Vector3i::Zero()}, next;
    parent[Eigen::Vector3i::Zero()] = {Eigen::Vector3i::Zero(), Move(0)};
    std::array<Move, kMaxMoves> order{0, 1, 2, 3, 4, 5};
    bool found = at_goal(Eigen::Vector3i::Zero());
    Eigen::Vector3i reached = Eigen::Vector3i::Zero();
    while (!found && !frontier.empty() && parent.size() < cap) {
      next.clear();
      for (const Eigen::Vector3i& c : frontier) {
        for (int i = nmoves - 1; i > 0; --i) std::swap(order[i], order[rng.below(i + 1)]);
        for (int i = 0; i < nmoves && !found; ++i) {
          const Move m = order[i];
          Eigen::Vector3i d = c;
          d[move_axis(m)] += move_sign(m);
          if (parent.count(d)) continue;
          if (!free.step_valid(pos(c), pos(d))) continue;
          parent[d] = {c, m};
          if (at_goal(d)) {
            found = true;
            reached = d;
          }
          next.push_back(d);
        }
        if (found) break;
      }
      frontier.swap(next);
    }
    if (!found) return out;
    std::vector<Move> moves;
    for (Eigen::Vector3i c = reached; c != Eigen::Vector3i::Zero(); c = parent[c].first)
      moves.push_back(parent[c].second);
    std::reverse(moves.begin(), moves.end());
    if (int(moves.size()) > max_steps) moves.resize(std::size_t(std::max(max_steps, 0)));
    out.solved = true;
    out.action.moves = std::move(moves);
    return out;
  };
}

}  // namespace ropras3::planner::solvers
