#include "sim/physics/environment.h"

#include <stdexcept>

namespace ropras3::sim::physics {
using planner::pomdp::State;

planner::Scene ScenarioPhysics::draw_scene(const world::World& world, planner::Rng&,
                                           const std::function<mjModel*()>&) const {
  return world.scene();
}

Environment::Environment(const world::World& world, const ScenarioPhysics& scenario,
                         SettleSettings settle)
    : world_(world), scenario_(scenario), physics_(world, settle), scene_(world.scene()) {}

planner::Scene Environment::draw_scene(planner::Rng& rng) {
  scene_ = scenario_.draw_scene(world_, rng, [this] {
    if (!episode_model_) episode_model_.reset(mj_copyModel(nullptr, world_.model()));
    return episode_model_.get();
  });
  if (episode_model_) physics_.use_model(episode_model_.get());
  return scene_;
}

void Environment::reset(const planner::pomdp::Model& model, planner::Rng& rng) {
  model_ = &model;
  state_ = model.sample_initial(rng);
  state_.t = 0;
  state_.terminal = false;
  std::vector<Eigen::Vector3d> robots;
  for (int r = 0; r < model.robots(); ++r) robots.push_back(model.robot_position(state_, r));
  if (int(world_.robots().size()) != model.robots())
    throw std::invalid_argument(
        world_.path() + ": the world has " + std::to_string(world_.robots().size()) +
        " robots but the scenario's model has " + std::to_string(model.robots()));
  physics_.place(robots);
  scenario_.place_props(physics_, model, state_);
  // The true state is what MuJoCo holds, not what was asked for.
  const int t = state_.t;
  state_ = read_state();
  state_.t = t;
}

bool Environment::in_bounds(const Eigen::Vector3d& p) const {
  const auto& b = scene_.bounds;
  const int dims = scene_.robot.dims;
  for (int a = 0; a < dims; ++a)
    if (p[a] < b.lo[a] || p[a] > b.hi[a]) return false;
  return true;
}

State Environment::read_state() const {
  State s = state_;
  for (int r = 0; r < model_->robots(); ++r) model_->set_robot_position(s, r, physics_.position(r));
  scenario_.read_props(physics_, *model_, s);
  return s;
}

TrueStep Environment::step(std::span<const planner::Move> intended, planner::Rng& rng,
                           const SubstepCallback& on_substep) {
  if (!model_) throw std::logic_error("Environment::step before reset");
  const planner::TaskParams& params = scene_.params;
  const int n = model_->robots();
  TrueStep out;
  out.actual.assign(intended.begin(), intended.begin() + n);
  // The slip is drawn here, from the world, by the scenario's rule.
  scenario_.slip(out.actual, *model_, params, rng);

  // A move off the map is refused before physics (the map's edge is not always a wall).
  std::vector<planner::Move> commanded = out.actual;
  std::vector<bool> refused(std::size_t(n), false);
  std::vector<Eigen::Vector3d> before = physics_.positions();
  for (int r = 0; r < n; ++r) {
    const Eigen::Vector3d to = before[r] + planner::move_delta(commanded[r], params.step_size);
    refused[r] = !in_bounds(to);
  }
  // Robots whose move is refused get a zero-length command: their waypoint is where they are.
  std::vector<planner::Move> joint(commanded.begin(), commanded.end());
  out.blocked = physics_.move(joint, params.step_size, on_substep, refused);
  for (int r = 0; r < n; ++r) out.blocked[r] = out.blocked[r] || refused[r];

  scenario_.move_props(physics_, scene_, *model_, rng);
  State next = read_state();
  next.t = state_.t + 1;
  next.terminal = false;
  const planner::pomdp::Step judged = model_->arrive(next, rng);
  state_ = judged.next;
  out.state = state_;
  out.obs = judged.obs;
  out.reward = judged.reward;
  out.terminal = state_.terminal;
  return out;
}

}  // namespace ropras3::sim::physics
