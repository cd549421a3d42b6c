#include "planner/motion/rrt_connect.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "planner/cpu_clock.h"

namespace ropras3::planner::motion {

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::Solved:
      return "solved";
    case PlanStatus::InvalidStart:
      return "invalid start";
    case PlanStatus::InvalidGoal:
      return "invalid goal";
    case PlanStatus::IterationCap:
      return "iteration cap";
    case PlanStatus::TimeCap:
      return "time cap";
    case PlanStatus::NodeCap:
      return "node cap";
    case PlanStatus::Unreachable:
      return "unreachable";
    case PlanStatus::Deadline:
      return "deadline";
  }
  return "?";
}

double now_seconds(PhaseClock clock) {
  if (clock == PhaseClock::None) return 0;
  if (clock == PhaseClock::ThreadCpu) return thread_cpu_seconds();  // the budgets' clock
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double path_length(const double* path, int points, int dims) {
  double total = 0;
  for (int i = 0; i + 1 < points; ++i) {
    double s = 0;
    for (int k = 0; k < dims; ++k) {
      const double d = path[(i + 1) * dims + k] - path[i * dims + k];
      s += d * d;
    }
    total += std::sqrt(s);
  }
  return total;
}

template <int D>
bool ConfigChecker<D>::valid(const double* q) const {
  if constexpr (D == 2)
    return checker_->valid({q[0], q[1], fixed_z_});
  else if constexpr (D == 3)
    return checker_->valid({q[0], q[1], q[2]});
  else
    return checker_->team_valid(std::span<const double>(q, D));
}

template <int D>
bool ConfigChecker<D>::motion_valid(const double* a, const double* b, std::uint64_t* states,
                                    SimdChecker::Witness* blocked) const {
  if constexpr (D == 2)
    return checker_->motion_valid({a[0], a[1], fixed_z_}, {b[0], b[1], fixed_z_}, resolution_,
                                  states, blocked);
  else if constexpr (D == 3)
    return checker_->motion_valid({a[0], a[1], a[2]}, {b[0], b[1], b[2]}, resolution_, states,
                                  blocked);
  else
    return checker_->team_motion_valid(std::span<const double>(a, D), std::span<const double>(b, D),
                                       resolution_, states);
}

template <int D>
bool ConfigChecker<D>::witness_blocks(const double* a, const double* b,
                                      const SimdChecker::Witness& w, std::uint64_t* states) const {
  if constexpr (D == 2)
    return checker_->witness_blocks({a[0], a[1], fixed_z_}, {b[0], b[1], fixed_z_}, resolution_, w,
                                    states);
  else if constexpr (D == 3)
    return checker_->witness_blocks({a[0], a[1], a[2]}, {b[0], b[1], b[2]}, resolution_, w, states);
  else
    return false;
}

template <int D>
bool ConfigChecker<D>::motion_valid_recent(const double* a, const double* b,
                                           std::span<SimdChecker::Witness> recent,
                                           std::uint64_t* states, int segments) const {
  if constexpr (D == 2)
    return checker_->motion_valid_recent({a[0], a[1], fixed_z_}, {b[0], b[1], fixed_z_},
                                         resolution_, recent, states, segments);
  else if constexpr (D == 3)
    return checker_->motion_valid_recent({a[0], a[1], a[2]}, {b[0], b[1], b[2]}, resolution_,
                                         recent, states, segments);
  else
    return motion_valid(a, b, states);
}

template <int D>
int ConfigChecker<D>::valid_prefix(const double* a, const double* b, int* segments,
                                   std::uint64_t* states) const {
  if constexpr (D == 2)
    return checker_->valid_prefix({a[0], a[1], fixed_z_}, {b[0], b[1], fixed_z_}, resolution_,
                                  segments, states);
  else if constexpr (D == 3)
    return checker_->valid_prefix({a[0], a[1], a[2]}, {b[0], b[1], b[2]}, resolution_, segments,
                                  states);
  else
    return checker_->team_valid_prefix(std::span<const double>(a, D), std::span<const double>(b, D),
                                       resolution_, segments, states);
}

template <int D>
RrtConnect<D>::Workspace::Workspace(int cap) : capacity(cap) {
  for (Tree& t : trees) {
    t.pts.resize(std::size_t(cap) * D);
    t.parent.resize(cap);
    t.witness.resize(cap);
    t.nn.reserve(cap);
  }
  path.resize(std::size_t(2 * cap) * D);
}

template <int D>
int full_step_segments(const ConfigSpace<D>& space, double range, double resolution) {
  if (!(range > 0) || !(resolution > 0)) return -1;
  // A step's computed length differs from range by a few units in the last place of the
  // coordinates (steer's and the checker's subtractions, products and square roots): relative to
  // range, below 1e-14 times (1 + the space's size / range). A count whose ratio stands 1e-6 of
  // itself from a whole number is then the same for every step; a space of more than 1e6 ranges
  // is not vouched for.
  double size = 0;
  for (int i = 0; i < D; ++i) size = std::max({size, std::abs(space.lo[i]), std::abs(space.hi[i])});
  if (!(size <= 1e6 * range)) return -1;
  const double x = range / resolution;
  if (!(x <= double(1 << 30))) return -1;  // motion_segments refuses these: it says why
  const double margin = 1e-6 * x;
  if (!(x - std::floor(x) > margin && std::ceil(x) - x > margin)) return -1;
  return int(std::ceil(x));
}

template <int D>
RrtConnect<D>::RrtConnect(const Space& space, const ConfigChecker<D>& checker,
                          const RrtSettings& settings)
    : space_(space),
      checker_(checker),
      settings_(settings),
      full_step_segments_(full_step_segments(space, settings.range, checker.resolution())) {}

template <int D>
int RrtConnect<D>::add(Tree& t, const double* q, int parent) const {
  const int id = t.size++;
  std::copy(q, q + D, t.pts.data() + std::size_t(id) * D);
  t.parent[id] = parent;
  t.witness[id] = {};
  t.nn.insert(t.pts.data());
  return id;
}

// One RRT step of t towards target, from node `from` (-1: the nearest node): a new node at
// most `range` away when the motion there is free. `reached`: the step ends at the target.
// With extend_to_collision a blocked step may still add its last free point (`blocked`).
template <int D>
bool RrtConnect<D>::grow(Tree& t, const double* target, int from, int& added, std::uint64_t& states,
                         bool& reached, bool& blocked) const {
  if (from < 0) from = t.nn.nearest(t.pts.data(), target);
  double q[D];
  const double* f = &t.pts[std::size_t(from) * D];
  reached = ConfigSpace<D>::steer(f, target, settings_.range, q);
  blocked = false;
  if (t.size >= settings_.max_nodes) return false;
  if (!settings_.extend_to_collision) {
    if (!checker_.motion_valid_recent(f, q, t.witness[std::size_t(from)], &states,
                                      reached ? -1 : full_step_segments_))
      return false;
    added = add(t, q, from);
    return true;
  }
  int n = 0;
  const int free = checker_.valid_prefix(f, q, &n, &states);
  if (free == n + 1) {
    added = add(t, q, from);
    return true;
  }
  if (free < 2) return false;
  double partial[D];
  const double frac = double(free - 1) / n;
  for (int i = 0; i < D; ++i) partial[i] = f[i] + (q[i] - f[i]) * frac;
  // The partial edge is sampled afresh: it must pass the same motion check as every edge.
  if (ConfigSpace<D>::distance(f, partial) < settings_.range / 8 ||
      !checker_.motion_valid(f, partial, &states))
    return false;
  reached = false;
  blocked = true;
  added = add(t, partial, from);
  return true;
}

template <int D>
void RrtConnect<D>::extract(const Workspace& ws, int tree_a, int node_a, int node_b,
                            Workspace& out) const {
  // tree_a's branch from its root to node_a, then tree b's from node_b (the same point as
  // node_a) up to its root; reversed when tree_a grew from the goal.
  const Tree& a = ws.trees[tree_a];
  const Tree& b = ws.trees[1 - tree_a];
  int n = 0;
  for (int v = node_a; v >= 0; v = a.parent[v]) ++n;
  int i = n - 1;
  for (int v = node_a; v >= 0; v = a.parent[v], --i)
    std::copy_n(&a.pts[std::size_t(v) * D], D, &out.path[std::size_t(i) * D]);
  for (int v = b.parent[node_b]; v >= 0; v = b.parent[v], ++n)
    std::copy_n(&b.pts[std::size_t(v) * D], D, &out.path[std::size_t(n) * D]);
  out.path_size = n;
  if (tree_a == 1)
    for (int lo = 0, hi = n - 1; lo < hi; ++lo, --hi)
      std::swap_ranges(&out.path[std::size_t(lo) * D], &out.path[std::size_t(lo) * D] + D,
                       &out.path[std::size_t(hi) * D]);
}

template <int D>
void RrtConnect<D>::shortcut(Workspace& ws, Rng& rng, std::uint64_t& states) const {
  double* p = ws.path.data();
  // Shortcuts found blocked since the path last changed (bit j of blocked[i], waypoints below
  // kMemo): a short path draws the same pair again and again, and its answer cannot change.
  constexpr int kMemo = 64;
  std::array<std::uint64_t, kMemo> blocked{};
  auto remove_between = [&](int i, int j) {  // keeps waypoints i and j, drops those between
    std::copy(p + std::size_t(j) * D, p + std::size_t(ws.path_size) * D,
              p + std::size_t(i + 1) * D);
    ws.path_size -= j - i - 1;
    blocked.fill(0);
  };
  // The obstacle that blocked the last shortcut: a path bent round an obstacle has most of its
  // shortcuts blocked by that one (tried first: its verdict is motion_valid's).
  SimdChecker::Witness last;
  auto free_shortcut = [&](int i, int j) {
    const bool memo = j < kMemo;
    if (memo && (blocked[std::size_t(i)] >> j & 1)) return false;
    const double* a = p + std::size_t(i) * D;
    const double* b = p + std::size_t(j) * D;
    if (!checker_.witness_blocks(a, b, last, &states) &&
        checker_.motion_valid(a, b, &states, &last))
      return true;
    if (memo) blocked[std::size_t(i)] |= std::uint64_t(1) << j;
    return false;
  };
  for (int k = 0; k < settings_.shortcut_attempts && ws.path_size > 2; ++k) {
    int i = int(rng.below(ws.path_size)), j = int(rng.below(ws.path_size));
    if (i > j) std::swap(i, j);
    if (j - i < 2) continue;
    if (free_shortcut(i, j)) remove_between(i, j);
  }
  // A last greedy pass on short paths: from each waypoint, jump to the farthest one visible.
  if (ws.path_size > 48) return;
  for (int i = 0; i + 2 < ws.path_size; ++i)
    for (int j = ws.path_size - 1; j >= i + 2; --j)
      if (free_shortcut(i, j)) {
        remove_between(i, j);
        break;
      }
}

template <int D>
typename RrtConnect<D>::Outcome RrtConnect<D>::plan(const double* start, const double* goal,
                                                    Rng& rng, Workspace& ws,
                                                    const SearchGate* gate) const {
  using Clock = std::chrono::steady_clock;
  const bool capped = settings_.max_seconds > 0;  // the reference policy's plans have no clock cap
  const auto t0 = capped ? Clock::now() : Clock::time_point{};
  const double phase0 = now_seconds(ws.clock);
  Outcome out;
  ws.path_size = 0;
  for (Tree& t : ws.trees) t.size = 0;
  auto stop_search = [&] {
    out.search_seconds = now_seconds(ws.clock) - phase0;
    out.tree_nodes = ws.trees[0].size + ws.trees[1].size;
  };
  if (!checker_.valid(start)) {
    out.status = PlanStatus::InvalidStart;
    stop_search();
    return out;
  }
  if (!checker_.valid(goal)) {
    out.status = PlanStatus::InvalidGoal;
    stop_search();
    return out;
  }
  out.states_checked = 2;
  // A straight line is the commonest answer in open space.
  if (checker_.motion_valid(start, goal, &out.states_checked)) {
    std::copy_n(start, D, ws.path.data());
    std::copy_n(goal, D, ws.path.data() + D);
    ws.path_size = 2;
    out.status = PlanStatus::Solved;
    out.straight = true;
    out.raw_cost = out.cost = ConfigSpace<D>::distance(start, goal);
    stop_search();
    return out;
  }
  if (gate && !gate->reachable(start, goal)) {
    out.status = PlanStatus::Unreachable;
    stop_search();
    return out;
  }
  for (Tree& t : ws.trees) {
    t.size = 0;
    t.nn.clear();
  }
  add(ws.trees[0], start, -1);
  add(ws.trees[1], goal, -1);
  int grow_from = 0;  // the tree extended towards the sample; the other connects to it
  double sample[D];
  for (out.iterations = 0; out.iterations < settings_.max_iterations; ++out.iterations) {
    if ((out.iterations & 31) == 31) {
      if ((capped &&
           std::chrono::duration<double>(Clock::now() - t0).count() > settings_.max_seconds) ||
          (ws.deadline > 0 && now_seconds(PhaseClock::Wall) > ws.deadline)) {
        out.status = PlanStatus::TimeCap;
        stop_search();
        return out;
      }
      if (ws.budget.passed()) {
        out.status = PlanStatus::Deadline;
        stop_search();
        return out;
      }
    }
    Tree& ta = ws.trees[grow_from];
    Tree& tb = ws.trees[1 - grow_from];
    if (ta.size >= settings_.max_nodes || tb.size >= settings_.max_nodes) {
      out.status = PlanStatus::NodeCap;
      stop_search();
      return out;
    }
    if (rng.bernoulli(settings_.goal_bias))
      std::copy_n(tb.pts.data(), D, sample);
    else
      space_.sample(rng, sample);
    int a_new = -1;
    bool reached = false, blocked = false;
    if (grow(ta, sample, -1, a_new, out.states_checked, reached, blocked)) {
      // Connect: step tb towards the new node until it arrives or is blocked, each step from
      // the node the last one added (no nearest-neighbour query after the first).
      const double* target = &ta.pts[std::size_t(a_new) * D];
      int b_new = -1;
      bool arrived = false;
      while (grow(tb, target, b_new, b_new, out.states_checked, arrived, blocked)) {
        if (blocked) break;
        if (arrived) {
          extract(ws, grow_from, a_new, b_new, ws);
          stop_search();
          out.raw_cost = path_length(ws.path.data(), ws.path_size, D);
          const double s0 = now_seconds(ws.clock);
          shortcut(ws, rng, out.states_checked);
          out.simplify_seconds = now_seconds(ws.clock) - s0;
          out.cost = path_length(ws.path.data(), ws.path_size, D);
          out.status = PlanStatus::Solved;
          ++out.iterations;
          return out;
        }
      }
    }
    grow_from = settings_.balance ? (ws.trees[0].size <= ws.trees[1].size ? 0 : 1) : 1 - grow_from;
  }
  out.status = PlanStatus::IterationCap;
  stop_search();
  return out;
}

template class ConfigChecker<2>;
template class ConfigChecker<3>;
template class ConfigChecker<12>;
template int full_step_segments(const ConfigSpace<2>&, double, double);
template int full_step_segments(const ConfigSpace<3>&, double, double);
template int full_step_segments(const ConfigSpace<12>&, double, double);
template class RrtConnect<2>;
template class RrtConnect<3>;
template class RrtConnect<12>;

}  // namespace ropras3::planner::motion
