// MotionPlanner: the reference policy's SBMP as the POMDP planner uses it. Built once per
// scene, it answers free-space queries for the generative model (valid, step_valid) and plans
// RRT-Connect paths turned into macro actions. Type-erased over the configuration dimension:
// 2 (x, y at robot.fixed_z), 3, or 3 * count for a team.
//
// Thread safety: every method is const. plan() with a caller-owned Workspace allocates nothing
// while it searches; plan() without one borrows a Workspace from an internal pool (a mutex
// guards only the borrowing), so one planner can serve all episode threads at once.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "planner/motion/rrt_connect.h"
#include "planner/motion/rrt_settings.h"
#include "planner/moves.h"
#include "planner/random.h"
#include "planner/scene.h"

namespace ropras3::planner::motion {

struct PlanResult {
  // Solved: a collision-free path was found (status says why not otherwise: invalid start or
  // goal, or the iteration, time or node cap). A failed plan has an empty path and an empty
  // macro action (0 steps): the caller decides what to do, and counts the failure.
  bool solved = false;
  PlanStatus status = PlanStatus::IterationCap;
  int dims = 0;
  std::vector<double> path;  // waypoints of dims coordinates, start first, goal last
  // The path as primitive moves (per robot for teams), each valid in the discrete model,
  // capped at max_steps; possibly shorter when a step towards the path is blocked.
  MacroAction macro;
  bool macro_reaches_goal = false;  // the moves end within step_size / 2 of the goal per axis
  int iterations = 0;
  int tree_nodes = 0;                // of both RRT-Connect trees
  std::uint64_t states_checked = 0;  // configurations checked (SIMD lanes included)
  double seconds = 0;                // the whole call, wall clock
  // The call's phases, timed with the workspace's clock: the search (the straight line, then
  // RRT-Connect), shortcutting the path, fashioning the macro action.
  double search_seconds = 0, simplify_seconds = 0, macro_seconds = 0;
  bool straight = false;  // the straight line start -> goal was free
  bool lattice = false;   // RRT-Connect gave up and the path is the move lattice's (rrt_settings.h)
  double raw_cost = 0, cost = 0;  // path length before and after shortcutting

  int waypoints() const { return dims > 0 ? int(path.size()) / dims : 0; }
  std::span<const double> waypoint(int i) const {
    return std::span<const double>(path).subspan(std::size_t(i) * dims, dims);
  }
};

class MotionPlanner {
 public:
  // Scratch for one plan() at a time: the trees, k-d links and path buffer.
  class Workspace {
   public:
    virtual ~Workspace() = default;
    // What PlanResult's phase times (search, simplify, macro) are measured with; None: not
    // measured (0). PlanResult::seconds, the whole call, is always measured.
    PhaseClock clock = PhaseClock::None;
    // The next plan()'s own time cap: a steady-clock time (now_seconds(PhaseClock::Wall)) after
    // which RRT-Connect stops as TimeCap (read every 32 iterations; the lattice fallback, a
    // bounded search, still runs after it). 0: none, only the settings' caps.
    double deadline = 0;
    // The planning call's deadline in the thread's CPU time (a solver's budget, cpu_clock.h),
    // read with the same iterations: past it RRT-Connect stops as PlanStatus::Deadline and the
    // lattice fallback is not tried (the budget is spent). None by default.
    Deadline budget;
  };

  // The planner of the scene's robot(s): dims() = robot.dims for one robot, 3 * count for a
  // team (teams of 4). Throws std::invalid_argument for an unusable robot or setting.
  static std::unique_ptr<MotionPlanner> create(const Scene& scene, const RrtSettings& = {});
  // One robot of the scene's shape alone (a team's drones planned one at a time, ignoring
  // each other): dims() = robot.dims.
  static std::unique_ptr<MotionPlanner> create_single(const Scene& scene, const RrtSettings& = {});
  virtual ~MotionPlanner() = default;

  virtual int dims() const = 0;
  virtual int robots() const = 0;
  // The resolved settings (defaults filled in).
  virtual const RrtSettings& settings() const = 0;

  // A configuration of dims() coordinates (exact checks, touching is a collision).
  virtual bool valid(std::span<const double> q) const = 0;
  // One robot centred at c (2-D robots: c.z() = robot.fixed_z).
  virtual bool valid(const Eigen::Vector3d& c) const = 0;
  // One robot's primitive move from -> to: both ends and the points between them, at most
  // settings().resolution apart, valid. A move that fails leaves the robot in place in the
  // generative model; macro actions only contain moves that pass.
  virtual bool step_valid(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const = 0;

  virtual std::unique_ptr<Workspace> make_workspace() const = 0;
  // Plans start -> goal (dims() coordinates each) and fashions the macro action (at most
  // max_steps joint steps). Deterministic for a given Rng state when the iteration cap, not
  // the time cap, ends a failed search. `out` is overwritten; reusing one avoids allocation.
  virtual void plan(std::span<const double> start, std::span<const double> goal, Rng& rng,
                    int max_steps, Workspace& ws, PlanResult& out) const = 0;
  PlanResult plan(std::span<const double> start, std::span<const double> goal, Rng& rng,
                  int max_steps, Workspace& ws) const;
  // With a pooled workspace, stopping at `budget` (Workspace::budget).
  PlanResult plan(std::span<const double> start, std::span<const double> goal, Rng& rng,
                  int max_steps, const Deadline& budget = {}) const;
  // One robot between two centres (the first dims() coordinates are used).
  PlanResult plan_point(const Eigen::Vector3d& start, const Eigen::Vector3d& goal, Rng& rng,
                        int max_steps, const Deadline& budget = {}) const;

 protected:
  virtual std::unique_ptr<Workspace> borrow() const = 0;
  virtual void give_back(std::unique_ptr<Workspace> ws) const = 0;
};

}  // namespace ropras3::planner::motion
