#include "planner/motion/macro_action.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "planner/motion/geometry.h"

namespace ropras3::planner::motion {

namespace {

using Eigen::Vector3d;

// Room for a macro action's moves in one allocation: a macro is at most max_steps steps (ten in
// the POMDP), and growing the vector by doubling cost four allocations a query. Larger caps
// (planning whole paths) grow as needed past kReserveSteps.
constexpr int kReserveSteps = 64;
void reserve_moves(MacroAction& a, int max_steps, int robots) {
  a.moves.reserve(std::size_t(std::clamp(max_steps, 0, kReserveSteps)) * std::size_t(robots));
}

// One robot walking a polyline of waypoints on the move lattice.
struct Walker {
  Vector3d pos, from;  // where it is, and the start of the segment it follows
  int next = 1;        // the waypoint it heads for
  int last_move = -1;
  bool done = false;
};

Vector3d waypoint(std::span<const double> path, int stride, int offset, int i, int dims,
                  double fixed_z) {
  const double* w = path.data() + std::size_t(i) * stride + offset;
  return {w[0], w[1], dims == 2 ? fixed_z : w[2]};
}

// The moves that bring the walker closer to its waypoint along an axis, best first (nearest
// the segment it follows); advances past waypoints already reached. Returns how many.
int progress_moves(Walker& w, std::span<const double> path, int stride, int offset, int count,
                   int dims, double fixed_z, double step, std::array<Move, kMaxMoves>& out) {
  while (!w.done) {
    const Vector3d target = waypoint(path, stride, offset, w.next, dims, fixed_z);
    const Vector3d diff = target - w.pos;
    int n = 0;
    for (int axis = 0; axis < dims; ++axis)
      if (std::abs(diff[axis]) > 0.5 * step) out[n++] = make_move(axis, diff[axis] > 0 ? 1 : -1);
    if (n > 0) {
      // Ranked by the distance of where each leads from the segment (only when there is a
      // choice: a division each).
      std::array<double, kMaxMoves> score{};
      if (n > 1)
        for (int i = 0; i < n; ++i)
          score[i] = sq_dist_point_segment(w.pos + move_delta(out[i], step), w.from, target);
      for (int i = 1; i < n; ++i)  // insertion sort of at most three moves
        for (int j = i; j > 0 && score[j] < score[j - 1]; --j) {
          std::swap(score[j], score[j - 1]);
          std::swap(out[j], out[j - 1]);
        }
      return n;
    }
    w.from = target;
    if (++w.next == count) w.done = true;
  }
  return 0;
}

}  // namespace

Fashioned fashion_macro(const SimdChecker& checker, std::span<const double> path, int dims,
                        const MacroOptions& o) {
  Fashioned f;
  f.action.robots = 1;
  const int count = int(path.size()) / dims;
  if (count == 0) return f;
  reserve_moves(f.action, o.max_steps, 1);
  const double z = checker.robot().fixed_z;
  Walker w;
  w.pos = w.from = waypoint(path, dims, 0, 0, dims, z);
  w.done = count == 1;
  // The steps are checked together (two passes below) only in scenes of few obstacles (the
  // tree's): among the grid's hundreds (Random3D) a macro's box is seldom clear and its chain
  // often blocked early, and the passes cost more than they saved (bench/README.md).
  const bool batched = o.batched && checker.broad_phase() == SimdChecker::BroadPhase::Tree;
  // Every position of the walk lies within max_steps moves of the start along each axis, and
  // within step / 2 of the waypoints' box (a move is made only towards a waypoint more than
  // step / 2 away along its axis, so it overshoots by less). When no obstacle or bound is near
  // the box both bounds leave, every move is free and the walk takes each first choice
  // unchecked: the same moves the checks would give, one broad-phase query instead of one a step.
  bool clear = false;
  if (batched && o.max_steps > 0 && !w.done) {
    Vector3d lo = w.pos, hi = w.pos;
    for (int i = 1; i < count; ++i) {
      const Vector3d p = waypoint(path, dims, 0, i, dims, z);
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const double flat = dims == 2 ? 0.0 : 1.0;  // a 2-D robot stays at its height
    const Vector3d r = Vector3d(1, 1, flat) * (o.step_size * o.max_steps);
    const Vector3d half = Vector3d(1, 1, flat) * (0.5 * o.step_size);
    clear = checker.box_clear((lo - half).cwiseMax(w.pos - r), (hi + half).cwiseMin(w.pos + r));
  }
  std::array<Move, kMaxMoves> moves;
  // Otherwise a first pass takes every step's first choice and checks the chain of those steps
  // at once (chain_valid_prefix: one broad-phase query, each step's verdict motion_valid's).
  // Its valid prefix is what the checked walk takes too (each of those first choices is free),
  // and the checked walk goes on from where the prefix ends. (The pass's arrays hold up to
  // kReserveSteps steps; longer walks are checked step by step.)
  if (batched && !clear && o.max_steps > 0 && o.max_steps <= kReserveSteps && !w.done) {
    std::array<Vector3d, kReserveSteps + 1> points;
    std::array<Walker, kReserveSteps + 1> after;  // the walker after each step of the pass
    std::array<Move, kReserveSteps> first;
    Walker trial = w;
    points[0] = trial.pos;
    after[0] = trial;
    int steps = 0;
    while (steps < o.max_steps) {
      if (progress_moves(trial, path, dims, 0, count, dims, z, o.step_size, moves) == 0) break;
      first[std::size_t(steps)] = moves[0];
      trial.pos = trial.pos + move_delta(moves[0], o.step_size);
      ++steps;
      points[std::size_t(steps)] = trial.pos;
      after[std::size_t(steps)] = trial;
    }
    const int free =
        checker.chain_valid_prefix(std::span(points.data(), std::size_t(steps) + 1), o.resolution);
    f.action.moves.insert(f.action.moves.end(), first.begin(), first.begin() + free);
    w = after[std::size_t(free)];
  }
  while (int(f.action.moves.size()) < o.max_steps) {
    const int n = progress_moves(w, path, dims, 0, count, dims, z, o.step_size, moves);
    if (n == 0) break;
    bool moved = false;
    for (int i = 0; i < n && !moved; ++i) {
      const Vector3d to = w.pos + move_delta(moves[i], o.step_size);
      if (clear || checker.motion_valid(w.pos, to, o.resolution)) {
        w.pos = to;
        f.action.moves.push_back(moves[i]);
        moved = true;
      }
    }
    if (!moved) break;
  }
  progress_moves(w, path, dims, 0, count, dims, z, o.step_size, moves);
  f.reached = w.done;
  return f;
}

Fashioned fashion_team_macro(const SimdChecker& checker, std::span<const double> path,
                             const MacroOptions& o) {
  Fashioned f;
  const int robots = checker.robot().count;
  const int stride = 3 * robots;
  f.action.robots = robots;
  const int count = int(path.size()) / stride;
  if (count == 0) return f;
  constexpr int kMaxTeam = 8;
  if (robots > kMaxTeam) return f;
  reserve_moves(f.action, o.max_steps, robots);
  std::array<Walker, kMaxTeam> w;
  std::array<double, 3 * kMaxTeam> here{}, there{};
  for (int r = 0; r < robots; ++r) {
    w[r].pos = w[r].from = waypoint(path, stride, 3 * r, 0, 3, 0);
    w[r].done = count == 1;
  }
  std::array<Move, kMaxMoves> moves;
  std::array<Move, kMaxTeam> joint{};
  const double step = o.step_size;
  for (int s = 0; s < o.max_steps; ++s) {
    bool all_done = true;
    bool stuck = false;
    std::array<Vector3d, kMaxTeam> next;
    for (int r = 0; r < robots && !stuck; ++r) {
      int n = progress_moves(w[r], path, stride, 3 * r, count, 3, 0, step, moves);
      all_done = all_done && w[r].done;
      if (n == 0) {
        // At its end: back along the last move's axis, else any free move.
        n = 0;
        if (w[r].last_move >= 0) {
          moves[n++] = Move(w[r].last_move ^ 1);
          moves[n++] = Move(w[r].last_move);
        }
        for (int m = 0; m < kMaxMoves; ++m)
          if (m != w[r].last_move && (w[r].last_move < 0 || m != (w[r].last_move ^ 1)))
            moves[n++] = Move(m);
      }
      bool chosen = false;
      for (int i = 0; i < n && !chosen; ++i) {
        const Vector3d to = w[r].pos + move_delta(moves[i], step);
        if (!checker.motion_valid(w[r].pos, to, o.resolution)) continue;
        bool apart = true;
        for (int q = 0; q < robots && apart; ++q) {
          if (q == r) continue;
          const Vector3d other = q < r ? next[q] : w[q].pos;
          const Vector3d d = to - other;
          apart = checker.robot().shape == RobotShape::Box
                      ? (d.array().abs() > 2 * checker.robot().half.array()).any()
                      : d.squaredNorm() > 4 * checker.robot().radius * checker.robot().radius;
        }
        if (!apart) continue;
        next[r] = to;
        joint[r] = moves[i];
        chosen = true;
      }
      stuck = !chosen;
    }
    if (all_done || stuck) break;
    for (int r = 0; r < robots; ++r)
      for (int k = 0; k < 3; ++k) {
        here[3 * r + k] = w[r].pos[k];
        there[3 * r + k] = next[r][k];
      }
    if (!checker.team_motion_valid(std::span<const double>(here.data(), stride),
                                   std::span<const double>(there.data(), stride), o.resolution))
      break;
    for (int r = 0; r < robots; ++r) {
      w[r].pos = next[r];
      w[r].last_move = joint[r];
      f.action.moves.push_back(joint[r]);
    }
  }
  bool done = true;
  for (int r = 0; r < robots; ++r) {
    progress_moves(w[r], path, stride, 3 * r, count, 3, 0, step, moves);
    done = done && w[r].done;
  }
  f.reached = done;
  return f;
}

}  // namespace ropras3::planner::motion
