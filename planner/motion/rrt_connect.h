// RrtConnect<D>: bidirectional RRT (Kuffner & LaValle's RRT-Connect) in a ConfigSpace<D>,
// with SIMD nearest neighbours (nearest.h), goal bias and random shortcutting of the found path.
// An extension from a node first tries the two obstacles that last blocked one from it (its
// witnesses: an exact probe each, SimdChecker::motion_valid_recent), which changes the time,
// never a verdict. Seeded (same Rng state, same path when the iteration cap binds before the time
// cap) and allocation-free once a Workspace is sized: trees, k-d links, the path and its scratch
// are all preallocated. The planner is const; concurrent calls need one Workspace each.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "planner/cpu_clock.h"
#include "planner/motion/config_space.h"
#include "planner/motion/nearest.h"
#include "planner/motion/rrt_settings.h"
#include "planner/motion/simd_checker.h"
#include "planner/random.h"

namespace ropras3::planner::motion {

// Why a plan ended.
// Unreachable: start and goal lie in different components of the move lattice (move_lattice.h).
enum class PlanStatus {
  Solved,
  InvalidStart,
  InvalidGoal,
  IterationCap,
  TimeCap,
  NodeCap,
  Unreachable,
  Deadline  // stopped by the caller's CPU-time deadline (Workspace::budget)
};
const char* to_string(PlanStatus s);

// The clock a plan's phases are timed with: none (the phase times stay 0: a planner inside a
// solver reads only the answer, and six readings of the steady clock a plan are 0.4 µs of a
// 7 µs Random3D #1 query), wall (steady) time (a vDSO read of about 70 ns here), or the calling
// thread's CPU time (a system call of 1-3 µs).
enum class PhaseClock { None, Wall, ThreadCpu };
double now_seconds(PhaseClock clock);
// Length of a path of `points` waypoints of D coordinates (Euclidean, configuration space).
double path_length(const double* path, int points, int dims);

// The validity checks of ConfigSpace<D> configurations through a SimdChecker: D = 2 puts the
// robot at z = fixed_z, D = 3 is one robot, D = 3 * count a team.
template <int D>
class ConfigChecker {
 public:
  ConfigChecker(const SimdChecker& checker, double resolution)
      : checker_(&checker), resolution_(resolution), fixed_z_(checker.robot().fixed_z) {}
  bool valid(const double* q) const;
  bool motion_valid(const double* a, const double* b, std::uint64_t* states,
                    SimdChecker::Witness* blocked = nullptr) const;
  // SimdChecker::witness_blocks for configurations (always false for teams).
  bool witness_blocks(const double* a, const double* b, const SimdChecker::Witness& w,
                      std::uint64_t* states) const;
  // SimdChecker::motion_valid_recent for configurations (teams: motion_valid, `recent` and
  // `segments` unused).
  bool motion_valid_recent(const double* a, const double* b, std::span<SimdChecker::Witness> recent,
                           std::uint64_t* states, int segments = -1) const;
  // SimdChecker::valid_prefix for configurations.
  int valid_prefix(const double* a, const double* b, int* segments, std::uint64_t* states) const;
  double resolution() const { return resolution_; }

 private:
  const SimdChecker* checker_;
  double resolution_;
  double fixed_z_;
};

// The sample count motion_segments(|q - a|, resolution) of every step q = steer(a, b, range)
// that stops short of b (length `range` up to rounding) between points of `space`, or -1 when
// rounding could change it (range / resolution within a millionth of its size of a whole
// number, a space far larger than the range, or a count motion_segments refuses). RRT-Connect
// passes it to the checker for those steps: a square root and a division fewer a step.
template <int D>
int full_step_segments(const ConfigSpace<D>& space, double range, double resolution);

// Asked once the straight line has failed, before the search: false ends the plan as
// Unreachable without an iteration.
class SearchGate {
 public:
  virtual ~SearchGate() = default;
  virtual bool reachable(const double* start, const double* goal) const = 0;
};

template <int D>
class RrtConnect {
 public:
  using Space = ConfigSpace<D>;

  struct Tree {
    std::vector<double> pts;  // node i at pts[i * D]
    std::vector<int> parent;
    // The obstacles that last blocked extensions from node i, the latest first: tried first on
    // the next one (a node hemmed in by obstacles is blocked by them again and again; Random3D).
    // Two: on Random3D #3 a quarter of the extensions a node's one witness missed were blocked
    // by another obstacle; a second one lowered Random3D's p95 by a few per cent (bench/README.md).
    static constexpr int kWitnesses = 2;
    std::vector<std::array<SimdChecker::Witness, kWitnesses>> witness;
    NearestNeighbors<D> nn;
    int size = 0;
  };
  struct Workspace {
    explicit Workspace(int capacity);
    int capacity;
    Tree trees[2];
    std::vector<double> path;  // waypoints, D each
    int path_size = 0;
    PhaseClock clock = PhaseClock::None;
    // This call's own cap, beside settings.max_seconds: a steady-clock time
    // (now_seconds(PhaseClock::Wall)) after which the search stops as TimeCap; read with the
    // iteration check every 32 iterations. 0: none.
    double deadline = 0;
    // The planning call's deadline in the thread's CPU time (a solver's budget), checked with
    // the same iterations; past it the search stops as PlanStatus::Deadline. None by default.
    Deadline budget;
  };
  struct Outcome {
    PlanStatus status = PlanStatus::IterationCap;
    int iterations = 0;
    std::uint64_t states_checked = 0;
    bool straight = false;          // solved by the straight line start -> goal
    int tree_nodes = 0;             // nodes of both trees when the search ended
    double search_seconds = 0;      // until a path was found (or the search gave up)
    double simplify_seconds = 0;    // shortcutting the found path
    double raw_cost = 0, cost = 0;  // path length before and after shortcutting
  };

  // settings must be resolved (resolve_settings).
  RrtConnect(const Space& space, const ConfigChecker<D>& checker, const RrtSettings& settings);
  int capacity() const { return settings_.max_nodes; }

  // Plans start -> goal; on success ws.path holds the shortcut path (start first, goal last).
  Outcome plan(const double* start, const double* goal, Rng& rng, Workspace& ws,
               const SearchGate* gate = nullptr) const;

 private:
  int add(Tree& t, const double* q, int parent) const;
  bool grow(Tree& t, const double* target, int from, int& added, std::uint64_t& states,
            bool& reached, bool& blocked) const;
  void extract(const Workspace& ws, int tree_a, int node_a, int node_b, Workspace& out) const;
  void shortcut(Workspace& ws, Rng& rng, std::uint64_t& states) const;

  Space space_;
  ConfigChecker<D> checker_;
  RrtSettings settings_;
  int full_step_segments_;  // full_step_segments(space_, range, resolution)
};

}  // namespace ropras3::planner::motion
