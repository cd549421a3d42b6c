#include "sim/physics/environment.h"

#include <stdexcept>

#include "planner/pomdp/rules.h"
#include "planner/scenarios/dronetag_model.h"

namespace ropras3::sim::physics {
namespace rules = planner::pomdp::rules;
using planner::pomdp::State;

Environment::Environment(const world::World& world, SettleSettings settle)
    : world_(world), physics_(world, settle), scene_(world.scene()) {}

planner::Scene Environment::draw_scene(planner::Rng& rng) {
  scene_ = world_.scene();
  if (scene_.params.scenario != "lightdark") return scene_;
  const rules::LightDarkRules ld = rules::LightDarkRules::from_params(scene_.params);
  const rules::LightDarkEpisode ep = rules::draw_lightdark_episode(scene_.bounds, rng, ld);
  rules::apply_lightdark_episode(scene_, ep);
  // Move the world's own light and goal sites to the episode's layout in a private copy of
  // the model, so the video shows the episode the agent faces.
  if (!episode_model_) episode_model_.reset(mj_copyModel(nullptr, world_.model()));
  mjModel* m = episode_model_.get();
  const auto& regions = world_.scene().regions;
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const int site = world_.region_site(i);
    if (site < 0) continue;
    // Sizes too: the world's light_half_width / goal_radius may differ from its sites'.
    if (regions[i].kind == planner::RegionKind::Light) {
      m->site_pos[3 * site] = ep.light_x;
      m->site_size[3 * site] = ld.light_half_width;
    }
    if (regions[i].kind == planner::RegionKind::Goal) {
      m->site_pos[3 * site] = ep.goal.x();
      m->site_pos[3 * site + 1] = ep.goal.y();
      m->site_size[3 * site] = ld.goal_radius;
    }
  }
  physics_.use_model(m);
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
  if (const auto* tag = dynamic_cast<const planner::scenarios::DroneTagModel*>(&model))
    physics_.set_target(tag->target_position(state_));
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
  if (const auto* tag = dynamic_cast<const planner::scenarios::DroneTagModel*>(model_))
    tag->set_target_position(s, physics_.target());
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
  if (params.scenario == "navigation")
    for (auto& m : out.actual) m = rules::draw_slip(m, model_->robot_dims(), params.slip_prob, rng);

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

  if (const auto* tag = dynamic_cast<const planner::scenarios::DroneTagModel*>(model_)) {
    // The target answers the drones' new positions, by the same rule the model predicts with.
    const std::vector<Eigen::Vector3d> drones = physics_.positions();
    const auto tag_rules = rules::DroneTagRules::from_scene(scene_);
    const Eigen::Vector3d next =
        rules::target_step(tag_rules, physics_.target(), drones, rng, tag->free_space().valid);
    physics_.set_target(next);
  }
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
