#include "planner/motion/motion_planner.h"

#include <fmt/format.h>

#include <chrono>
#include <mutex>
#include <stdexcept>

#include "planner/motion/macro_action.h"
#include "planner/motion/move_lattice.h"
#include "planner/motion/scalar_checker.h"
#include "planner/motion/simd_checker.h"

namespace ropras3::planner::motion {

namespace {

// The scene with the robot grown by `margin` (and the bounds by as much, so that growing
// only affects obstacles): what the planner's own edges are checked against.
Scene grown(const Scene& scene, double margin) {
  Scene s = scene;
  s.robot.half.array() += margin;
  s.robot.radius += margin;
  s.bounds.lo.array() -= margin;
  s.bounds.hi.array() += margin;
  return s;
}

template <int D>
class PlannerImpl final : public MotionPlanner {
 public:
  using Rrt = RrtConnect<D>;
  struct Ws final : Workspace {
    explicit Ws(int capacity) : rrt(capacity) {}
    typename Rrt::Workspace rrt;
    MoveLattice::Scratch lattice;
    std::vector<int> lattice_path;
  };
  // The lattice's side of one query: the nodes start and goal attach to, found when first
  // needed (after the straight line failed).
  struct Ends final : SearchGate {
    const MoveLattice* lattice;
    mutable std::array<int, 8> from{}, to{};
    mutable int n_from = 0, n_to = 0;
    mutable bool attached = false;
    void attach(const double* start, const double* goal) const {
      if (attached) return;
      attached = true;
      n_from = lattice->attach(point(start), from);
      n_to = lattice->attach(point(goal), to);
    }
    bool reachable(const double* start, const double* goal) const override {
      // Both cells' free corners in one component (the common case): no motion to check.
      const int c = lattice->corner_component(point(start));
      if (c >= 0 && c == lattice->corner_component(point(goal))) return true;
      attach(start, goal);
      // Off the lattice (no node attaches): no verdict, RRT-Connect decides.
      if (n_from == 0 || n_to == 0) return true;
      return lattice->connected(std::span(from.data(), n_from), std::span(to.data(), n_to));
    }
    double fixed_z = 0;
    Eigen::Vector3d point(const double* q) const {
      Eigen::Vector3d p(0, 0, fixed_z);
      for (int i = 0; i < std::min(D, 3); ++i) p[i] = q[i];
      return p;
    }
  };

  PlannerImpl(const Scene& scene, const RrtSettings& settings)
      : settings_(resolve_settings(settings, scene, D)),
        exact_(scene),
        edges_(settings_.margin > 0 ? grown(scene, settings_.margin) : scene),
        rrt_(space_for(scene), ConfigChecker<D>(edges_, settings_.resolution), settings_),
        step_size_(scene.params.step_size) {
    if (!(step_size_ > 0))
      throw std::invalid_argument(
          fmt::format("scene.params.step_size = {}: must be > 0", step_size_));
    if (D <= 3 && settings_.lattice_fallback)
      lattice_ = MoveLattice(edges_, scene, settings_.resolution);
    // One workspace made now, outside every plan's budget: its buffers (both trees at
    // max_nodes) are the largest allocation a query makes, and made inside the first query of
    // the first plan they ran past that plan's deadline (35 ms for 100 000 nodes under ASan on
    // a loaded machine: SolverDeadline.OneQueryRunsToTheBudgetAndNoneStartsAfterIt).
    pool_.push_back(make_workspace());
  }

  int dims() const override { return D; }
  int robots() const override { return D == 12 ? exact_.robot().count : 1; }
  const RrtSettings& settings() const override { return settings_; }

  bool valid(std::span<const double> q) const override {
    check_size(q, "valid");
    return ConfigChecker<D>(exact_, settings_.resolution).valid(q.data());
  }
  bool valid(const Eigen::Vector3d& c) const override { return exact_.valid(c); }
  bool step_valid(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const override {
    return exact_.motion_valid(from, to, settings_.resolution);
  }

  std::unique_ptr<Workspace> make_workspace() const override {
    return std::make_unique<Ws>(rrt_.capacity());
  }

  void plan(std::span<const double> start, std::span<const double> goal, Rng& rng, int max_steps,
            Workspace& workspace, PlanResult& out) const override {
    const auto t0 = std::chrono::steady_clock::now();
    check_size(start, "plan: start");
    check_size(goal, "plan: goal");
    auto* ws = dynamic_cast<Ws*>(&workspace);
    if (!ws) throw std::invalid_argument("plan: the workspace was made by another planner");
    // A workspace of another planner of the same kind fits when its trees hold as many nodes
    // as this planner's grow to; a smaller one would be written past its end.
    if (ws->rrt.capacity < rrt_.capacity())
      throw std::invalid_argument(
          fmt::format("plan: the workspace's trees hold {} nodes, this planner's grow to {} "
                      "(settings.max_nodes): make the workspace with this planner",
                      ws->rrt.capacity, rrt_.capacity()));
    ws->rrt.clock = ws->clock;
    ws->rrt.deadline = ws->deadline;
    ws->rrt.budget = ws->budget;
    Ends ends;
    ends.lattice = &lattice_;
    ends.fixed_z = exact_.robot().fixed_z;
    typename Rrt::Outcome o =
        rrt_.plan(start.data(), goal.data(), rng, ws->rrt, lattice_.usable() ? &ends : nullptr);
    out.lattice = false;
    if (lattice_.usable() && (o.status == PlanStatus::IterationCap ||
                              o.status == PlanStatus::NodeCap || o.status == PlanStatus::TimeCap)) {
      // RRT-Connect gave up: the lattice's fewest-moves path, start and goal at its ends.
      const double l0 = now_seconds(ws->clock);
      ends.attach(start.data(), goal.data());
      if (lattice_.shortest(std::span(ends.from.data(), ends.n_from),
                            std::span(ends.to.data(), ends.n_to), ws->lattice, ws->lattice_path)) {
        // start, the nodes (the first dropped when start is that node), goal (the same).
        auto& path = ws->rrt.path;
        const std::size_t need = (ws->lattice_path.size() + 2) * D;
        if (path.size() < need) path.resize(need);
        int n = 0;
        auto put = [&](const Eigen::Vector3d& p) {
          if (n > 0 && (ends.point(&path[std::size_t(n - 1) * D]) - p).squaredNorm() == 0) return;
          for (int i = 0; i < std::min(D, 3); ++i) path[std::size_t(n) * D + i] = p[i];
          ++n;
        };
        put(ends.point(start.data()));
        for (int v : ws->lattice_path) put(lattice_.position(v));
        put(ends.point(goal.data()));
        ws->rrt.path_size = n;
        o.status = PlanStatus::Solved;
        o.raw_cost = o.cost = path_length(path.data(), n, D);
        out.lattice = true;
      }
      o.search_seconds += now_seconds(ws->clock) - l0;
    }
    out.solved = o.status == PlanStatus::Solved;
    out.status = o.status;
    out.dims = D;
    out.iterations = o.iterations;
    out.tree_nodes = o.tree_nodes;
    out.states_checked = o.states_checked;
    out.search_seconds = o.search_seconds;
    out.simplify_seconds = o.simplify_seconds;
    out.macro_seconds = 0;
    out.straight = o.straight;
    out.raw_cost = o.raw_cost;
    out.cost = o.cost;
    out.path.assign(ws->rrt.path.begin(),
                    ws->rrt.path.begin() + std::size_t(ws->rrt.path_size) * D);
    out.macro = MacroAction{};
    out.macro.robots = robots();
    out.macro_reaches_goal = false;
    if (out.solved) {
      const double m0 = now_seconds(ws->clock);
      const MacroOptions mo{step_size_, max_steps, settings_.resolution};
      Fashioned f = D == 12 ? fashion_team_macro(exact_, out.path, mo)
                            : fashion_macro(exact_, out.path, D, mo);
      out.macro = std::move(f.action);
      out.macro_reaches_goal = f.reached;
      out.macro_seconds = now_seconds(ws->clock) - m0;
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

 protected:
  std::unique_ptr<Workspace> borrow() const override {
    {
      std::lock_guard lock(pool_mutex_);
      if (!pool_.empty()) {
        auto ws = std::move(pool_.back());
        pool_.pop_back();
        return ws;
      }
    }
    return make_workspace();
  }
  void give_back(std::unique_ptr<Workspace> ws) const override {
    std::lock_guard lock(pool_mutex_);
    pool_.push_back(std::move(ws));
  }

 private:
  static void check_size(std::span<const double> q, const char* what) {
    if (q.size() != std::size_t(D))
      throw std::invalid_argument(fmt::format(
          "{}: {} coordinates given, the planner's configurations have {}", what, q.size(), D));
  }

  static ConfigSpace<D> space_for(const Scene& scene) {
    const Robot& r = scene.robot;
    const Eigen::Vector3d ext =
        r.shape == RobotShape::Box ? r.half : Eigen::Vector3d::Constant(r.radius);
    ConfigSpace<D> space;
    const int per_robot = D == 2 ? 2 : 3;
    for (int i = 0; i < D; ++i) {
      const int axis = i % per_robot;
      space.lo[i] = scene.bounds.lo[axis] + ext[axis];
      space.hi[i] = scene.bounds.hi[axis] - ext[axis];
      if (!(space.lo[i] <= space.hi[i]))
        throw std::invalid_argument(fmt::format(
            "scene.bounds [{}, {}] along axis {}: no room for a robot of half-extent {}",
            scene.bounds.lo[axis], scene.bounds.hi[axis], axis, ext[axis]));
    }
    return space;
  }

  RrtSettings settings_;
  SimdChecker exact_;
  SimdChecker edges_;
  Rrt rrt_;
  double step_size_;
  MoveLattice lattice_;  // unusable for teams, or with settings.lattice_fallback off
  mutable std::mutex pool_mutex_;
  mutable std::vector<std::unique_ptr<Workspace>> pool_;
};

}  // namespace

std::unique_ptr<MotionPlanner> MotionPlanner::create(const Scene& scene,
                                                     const RrtSettings& settings) {
  const Robot& r = scene.robot;
  validate_robot(r);
  if (r.count == 1) return create_single(scene, settings);
  if (r.count == 4 && r.dims == 3) return std::make_unique<PlannerImpl<12>>(scene, settings);
  throw std::invalid_argument(fmt::format(
      "scene.robot: teams of {} robots in {} dimensions are not supported (one robot, or four "
      "3-D drones)",
      r.count, r.dims));
}

std::unique_ptr<MotionPlanner> MotionPlanner::create_single(const Scene& scene,
                                                            const RrtSettings& settings) {
  validate_robot(scene.robot);
  if (scene.robot.dims == 2) return std::make_unique<PlannerImpl<2>>(scene, settings);
  return std::make_unique<PlannerImpl<3>>(scene, settings);
}

PlanResult MotionPlanner::plan(std::span<const double> start, std::span<const double> goal,
                               Rng& rng, int max_steps, Workspace& ws) const {
  PlanResult out;
  plan(start, goal, rng, max_steps, ws, out);
  return out;
}

PlanResult MotionPlanner::plan(std::span<const double> start, std::span<const double> goal,
                               Rng& rng, int max_steps, const Deadline& budget) const {
  std::unique_ptr<Workspace> ws = borrow();
  ws->budget = budget;
  PlanResult out;
  try {
    plan(start, goal, rng, max_steps, *ws, out);
  } catch (...) {
    give_back(std::move(ws));
    throw;
  }
  give_back(std::move(ws));
  return out;
}

PlanResult MotionPlanner::plan_point(const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                                     Rng& rng, int max_steps, const Deadline& budget) const {
  if (dims() > 3)
    throw std::invalid_argument(
        fmt::format("plan_point: the planner plans {}-D team configurations", dims()));
  return plan(std::span<const double>(start.data(), dims()),
              std::span<const double>(goal.data(), dims()), rng, max_steps, budget);
}

}  // namespace ropras3::planner::motion
