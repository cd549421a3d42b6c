#include "planner/motion/motion_planner.h"

#include <fmt/format.h>

#include <chrono>
#include <mutex>
#include <stdexcept>

#include "planner/motion/macro_action.h"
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
    const typename Rrt::Outcome o = rrt_.plan(start.data(), goal.data(), rng, ws->rrt);
    out.solved = o.status == PlanStatus::Solved;
    out.status = o.status;
    out.dims = D;
    out.iterations = o.iterations;
    out.states_checked = o.states_checked;
    out.path.assign(ws->rrt.path.begin(),
                    ws->rrt.path.begin() + std::size_t(ws->rrt.path_size) * D);
    out.macro = MacroAction{};
    out.macro.robots = robots();
    out.macro_reaches_goal = false;
    if (out.solved) {
      const MacroOptions mo{step_size_, max_steps, settings_.resolution};
      Fashioned f = D == 12 ? fashion_team_macro(exact_, out.path, mo)
                            : fashion_macro(exact_, out.path, D, mo);
      out.macro = std::move(f.action);
      out.macro_reaches_goal = f.reached;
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
                               Rng& rng, int max_steps) const {
  std::unique_ptr<Workspace> ws = borrow();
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
                                     Rng& rng, int max_steps) const {
  if (dims() > 3)
    throw std::invalid_argument(
        fmt::format("plan_point: the planner plans {}-D team configurations", dims()));
  return plan(std::span<const double>(start.data(), dims()),
              std::span<const double>(goal.data(), dims()), rng, max_steps);
}

}  // namespace ropras3::planner::motion
