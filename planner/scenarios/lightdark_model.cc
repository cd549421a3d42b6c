#include "planner/scenarios/lightdark_model.h"

#include <stdexcept>

namespace ropras3::planner::scenarios {

LightDarkModel::LightDarkModel(const Scene& scene)
    : Model(scene),
      episode_(rules::lightdark_episode_of(scene)),
      rules_(rules::LightDarkRules::from_params(scene.params)) {
  lights_ = scene_.regions_of(RegionKind::Light);
  goals_ = scene_.regions_of(RegionKind::Goal);
  if (lights_.empty()) throw std::invalid_argument("lightdark: the scene has no light* region");
  if (goals_.empty()) throw std::invalid_argument("lightdark: the scene has no goal* region");
  light_set_ = pomdp::RegionSet(lights_, true);
  goal_set_ = pomdp::RegionSet(goals_, true);
}

Eigen::Vector3d LightDarkModel::robot_position(const State& s, int) const {
  return {s.x[0], s.x[1], scene_.robot.fixed_z};
}

Step LightDarkModel::step(const State& s, std::span<const Move> joint, Rng& rng) const {
  State next = s;
  const Eigen::Vector3d to = robot_position(s, 0) + move_delta(joint[0], scene_.params.step_size);
  const auto& b = scene_.bounds;
  if (to.x() >= b.lo.x() && to.x() <= b.hi.x() && to.y() >= b.lo.y() && to.y() <= b.hi.y()) {
    next.x[0] = to.x();
    next.x[1] = to.y();
  }
  next.t = s.t + 1;
  return arrive(next, rng);
}

Step LightDarkModel::arrive(const State& next, Rng& rng) const {
  Step st;
  st.next = next;
  const auto out = rules::navigation_outcome(goal_set_, pomdp::RegionSet(), robot_position(next, 0),
                                             scene_.params, next.t, rules_.timeout_reward);
  st.reward = out.reward;
  st.next.terminal = out.terminal;
  st.obs.terminal = out.terminal;
  const Eigen::Vector3d p = robot_position(next, 0);
  if (lit(p)) {
    const Eigen::Vector3d r = rules::noisy_reading(p, 2, scene_.params.obs_noise, rng);
    st.obs.reading = true;
    st.obs.n = 2;
    st.obs.v[0] = r.x();
    st.obs.v[1] = r.y();
  }
  return st;
}

double LightDarkModel::log_likelihood(const Observation& o, const State& next) const {
  if (o.terminal != next.terminal) return kImpossibleLogLikelihood;
  const Eigen::Vector3d p = robot_position(next, 0);
  const bool in_light = lit(p);
  if (!o.reading) return in_light ? kImpossibleLogLikelihood : 0.0;
  if (!in_light) return kImpossibleLogLikelihood;
  return std::max(kImpossibleLogLikelihood, rules::reading_log_density({o.v[0], o.v[1], p.z()}, p,
                                                                       2, scene_.params.obs_noise));
}

State LightDarkModel::sample_initial(Rng& rng) const {
  const Eigen::Vector3d p =
      rules::draw_lightdark_start(scene_, episode_.start_mean, rules_.start_sigma, rng);
  State s;
  s.x[0] = p.x();
  s.x[1] = p.y();
  return s;
}

}  // namespace ropras3::planner::scenarios
