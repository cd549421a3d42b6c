#include "planner/motion/macro_action.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "planner/motion/geometry.h"
#include "planner/motion/kernels.h"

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

// How much of the moves' order a caller uses: none (it only advances the walker past reached
// waypoints), the best move (a walk that takes first choices: the unchecked walk and the first
// pass), or the whole order (a walk that tries the next move when one is blocked).
enum class Rank { None, First, All };

// The moves that bring the walker closer to its waypoint along an axis, best first (nearest
// the segment it follows) and, with Rank::All, the rest in that order; advances past waypoints
// already reached. Returns how many. Flattened: GCC kept the scoring kernel a call, and inlined
// it measured 590 -> 555 ns a Drone Tag macro (bench/README.md, 2026-12-25 evening).
[[gnu::flatten]] int progress_moves(Walker& w, std::span<const double> path, int stride, int offset,
                                    int count, int dims, double fixed_z, double step, Rank rank,
                                    std::array<Move, kMaxMoves>& out) {
  while (!w.done) {
    const Vector3d target = waypoint(path, stride, offset, w.next, dims, fixed_z);
    const Vector3d diff = target - w.pos;
    int n = 0;
    for (int axis = 0; axis < dims; ++axis)
      if (std::abs(diff[axis]) > 0.5 * step) out[n++] = make_move(axis, diff[axis] > 0 ? 1 : -1);
    if (n > 0) {
      // Ranked by the distance of where each leads from the segment, only when there is a
      // choice and the caller uses it. The kernel is called inline: the same arithmetic as
      // geometry.h's sq_dist_point_segment, so the same scores.
      if (n == 1 || rank == Rank::None) return n;
      std::array<double, kMaxMoves> score{};
      for (int i = 0; i < n; ++i) {
        const Vector3d p = w.pos + move_delta(out[i], step);
        score[i] =
            kernel::sq_dist_point_segment(kernel::P3<double>{p.x(), p.y(), p.z()}, w.from, target);
      }
      if (rank == Rank::First) {
        // The first of the lowest scores, the move the stable sort below puts first: a walk
        // that takes first choices never reads the rest of the order.
        int best = 0;
        for (int i = 1; i < n; ++i) best = score[i] < score[best] ? i : best;
        std::swap(out[0], out[best]);
        return n;
      }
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
    // The walker after each step of the pass: its position (points), the waypoint it heads for
    // and whether it is done; the segment's start is the waypoint before (Walker::from). Not
    // whole Walkers: building 65 of them took a Drone Tag macro from 491 to 571 ns.
    std::array<int, kReserveSteps + 1> next_after;
    std::array<bool, kReserveSteps + 1> done_after;
    std::array<Move, kReserveSteps> first;
    Walker trial = w;
    points[0] = trial.pos;
    next_after[0] = trial.next;
    done_after[0] = trial.done;
    int steps = 0;
    while (steps < o.max_steps) {
      if (progress_moves(trial, path, dims, 0, count, dims, z, o.step_size, Rank::First, moves) ==
          0)
        break;
      first[std::size_t(steps)] = moves[0];
      trial.pos = trial.pos + move_delta(moves[0], o.step_size);
      ++steps;
      points[std::size_t(steps)] = trial.pos;
      next_after[std::size_t(steps)] = trial.next;
      done_after[std::size_t(steps)] = trial.done;
    }
    const int free =
        checker.chain_valid_prefix(std::span(points.data(), std::size_t(steps) + 1), o.resolution);
    f.action.moves.insert(f.action.moves.end(), first.begin(), first.begin() + free);
    w.pos = points[std::size_t(free)];
    w.next = next_after[std::size_t(free)];
    w.done = done_after[std::size_t(free)];
    w.from = waypoint(path, dims, 0, w.next - 1, dims, z);
  }
  while (int(f.action.moves.size()) < o.max_steps) {
    // The best move first; the whole order only when it is blocked (asked again from where the
    // walker now is: the same moves, sorted, the blocked one still first).
    const int n = progress_moves(w, path, dims, 0, count, dims, z, o.step_size, Rank::First, moves);
    if (n == 0) break;
    bool moved = false;
    for (int i = 0; i < n && !moved; ++i) {
      if (i == 1) progress_moves(w, path, dims, 0, count, dims, z, o.step_size, Rank::All, moves);
      const Vector3d to = w.pos + move_delta(moves[i], o.step_size);
      if (clear || checker.motion_valid(w.pos, to, o.resolution)) {
        w.pos = to;
        f.action.moves.push_back(moves[i]);
        moved = true;
      }
    }
    if (!moved) break;
  }
  progress_moves(w, path, dims, 0, count, dims, z, o.step_size, Rank::None, moves);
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
      int n = progress_moves(w[r], path, stride, 3 * r, count, 3, 0, step, Rank::All, moves);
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
    progress_moves(w[r], path, stride, 3 * r, count, 3, 0, step, Rank::None, moves);
    done = done && w[r].done;
  }
  f.reached = done;
  return f;
}

}  // namespace ropras3::planner::motion
