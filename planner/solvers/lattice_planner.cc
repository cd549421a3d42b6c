#include "planner/solvers/lattice_planner.h"

#include <algorithm>
#include <cmath>
#include <queue>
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

struct Entry {
  int f, g;
  std::uint64_t tie;
  Eigen::Vector3i cell;
  // std::priority_queue pops the largest: smallest f first, then deepest g, then the tie.
  bool operator<(const Entry& o) const {
    if (f != o.f) return f > o.f;
    if (g != o.g) return g < o.g;
    return tie < o.tie;
  }
};

struct Visit {
  Eigen::Vector3i parent;
  Move move;
  int g;
  bool closed;
};

}  // namespace

PlanFn lattice_plan_fn(const Scene& scene, pomdp::FreeSpace free, std::size_t max_nodes) {
  const double step = scene.params.step_size;
  const int axes = scene.robot.dims;
  const Bounds bounds = scene.bounds;
  return [=](const Eigen::Vector3d& start, const Eigen::Vector3d& goal, Rng& rng, int max_steps,
             const Deadline& deadline) -> SbmpResult {
    Deadline stop = deadline;  // checked every 64 expansions, as RRT-Connect checks its own
    SbmpResult out;
    out.action.robots = 1;
    auto pos = [&](const Eigen::Vector3i& c) -> Eigen::Vector3d {
      return start + step * c.cast<double>();
    };
    // The goal in lattice units; reached within half a step on every axis.
    Eigen::Vector3d g_units = (goal - start) / step;
    if (axes == 2) g_units.z() = 0;
    auto h = [&](const Eigen::Vector3i& c) {
      int sum = 0;
      for (int a = 0; a < axes; ++a)
        sum += std::max(0, int(std::ceil(std::abs(g_units[a] - c[a]) - 0.5 - 1e-9)));
      return sum;
    };
    std::size_t cap = max_nodes;
    if (cap == 0) {
      const Eigen::Vector3d ext = (bounds.hi - bounds.lo) / step;
      cap = std::size_t((ext.x() + 2) * (ext.y() + 2) * (axes == 3 ? ext.z() + 2 : 1));
    }
    std::unordered_map<Eigen::Vector3i, Visit, CellHash> seen;
    std::priority_queue<Entry> open;
    const Eigen::Vector3i origin = Eigen::Vector3i::Zero();
    seen[origin] = {origin, Move(0), 0, false};
    open.push({h(origin), 0, rng(), origin});
    bool found = false;
    Eigen::Vector3i reached = origin;
    for (std::size_t expanded = 1; !open.empty() && seen.size() <= cap; ++expanded) {
      if ((expanded & 63) == 0 && stop.passed()) {
        out.stopped = true;
        return out;
      }
      const Entry e = open.top();
      open.pop();
      Visit& v = seen[e.cell];
      if (v.closed || e.g != v.g) continue;
      v.closed = true;
      if (h(e.cell) == 0) {
        found = true;
        reached = e.cell;
        break;
      }
      for (int m = 0; m < 2 * axes; ++m) {
        Eigen::Vector3i d = e.cell;
        d[move_axis(Move(m))] += move_sign(Move(m));
        const auto it = seen.find(d);
        if (it != seen.end() && it->second.g <= e.g + 1) continue;
        if (!free.step_valid(pos(e.cell), pos(d))) continue;
        seen[d] = {e.cell, Move(m), e.g + 1, false};
        open.push({e.g + 1 + h(d), e.g + 1, rng(), d});
      }
    }
    if (!found) return out;
    std::vector<Move> moves;
    for (Eigen::Vector3i c = reached; c != origin;) {
      const Visit& v = seen[c];
      moves.push_back(v.move);
      c = v.parent;
    }
    std::reverse(moves.begin(), moves.end());
    if (int(moves.size()) > max_steps) moves.resize(std::size_t(std::max(max_steps, 0)));
    out.solved = true;
    out.action.moves = std::move(moves);
    return out;
  };
}

}  // namespace ropras3::planner::solvers
