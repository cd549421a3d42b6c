#include "planner/scenarios/navigation_model.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "planner/scenarios/rules.h"

namespace ropras3::planner::scenarios {

NavigationModel::NavigationModel(const Scene& scene, FreeSpace free)
    : Model(scene), free_(std::move(free)), planar_(scene.robot.dims == 2) {
  if (scene_.robot.count != 1)
    throw std::invalid_argument(fmt::format(
        "navigation: the scene's robot.count is {}, the navigation model drives one robot",
        scene_.robot.count));
  if (!free_.step_valid || !free_.valid)
    throw std::invalid_argument("navigation: the FreeSpace needs valid and step_valid");
  goals_ = scene_.regions_of(RegionKind::Goal);
  dangers_ = scene_.regions_of(RegionKind::Danger);
  landmarks_ = scene_.regions_of(RegionKind::Landmark);
  spawns_ = scene_.regions_of(RegionKind::Spawn);
  if (goals_.empty()) throw std::invalid_argument("navigation: the scene has no goal* region");
  if (spawns_.empty()) throw std::invalid_argument("navigation: the scene has no spawn* region");
  goal_set_ = pomdp::RegionSet(goals_, planar_);
  danger_set_ = pomdp::RegionSet(dangers_, planar_);
  landmark_set_ = pomdp::RegionSet(landmarks_, planar_);
}

Eigen::Vector3d NavigationModel::robot_position(const State& s, int) const {
  return {s.x[0], s.x[1], planar_ ? scene_.robot.fixed_z : s.x[2]};
}

void NavigationModel::set_position(State& s, const Eigen::Vector3d& p) const {
  for (int a = 0; a < robot_dims(); ++a) s.x[a] = p[a];
}

bool NavigationModel::in_landmark(const Eigen::Vector3d& p) const {
  return landmark_set_.contains(p);
}

State NavigationModel::apply(const State& s, Move actual) const {
  State n = s;
  const Eigen::Vector3d from = robot_position(s, 0);
  const Eigen::Vector3d to = from + move_delta(actual, scene_.params.step_size);
  if (free_.step_valid(from, to)) set_position(n, to);
  n.t = s.t + 1;
  return n;
}

State NavigationModel::transition(const State& s, std::span<const Move> joint, Rng& rng) const {
  State n = apply(s, rules::draw_slip(joint[0], robot_dims(), scene_.params.slip_prob, rng));
  const auto out = rules::navigation_outcome(goal_set_, danger_set_, robot_position(n, 0),
                                             scene_.params, n.t, 0.0);
  n.terminal = out.terminal;
  return n;
}

Observation NavigationModel::observe(const State& s, Rng& rng) const {
  Observation o;
  o.terminal = s.terminal;
  const Eigen::Vector3d p = robot_position(s, 0);
  if (!in_landmark(p)) return o;
  const Eigen::Vector3d r = rules::noisy_reading(p, robot_dims(), scene_.params.obs_noise, rng);
  o.reading = true;
  o.n = std::uint8_t(robot_dims());
  for (int a = 0; a < robot_dims(); ++a) o.v[a] = r[a];
  return o;
}

Step NavigationModel::arrive(const State& next, Rng& rng) const {
  Step st;
  st.next = next;
  const auto out = rules::navigation_outcome(goal_set_, danger_set_, robot_position(next, 0),
                                             scene_.params, next.t, 0.0);
  st.reward = out.reward;
  st.next.terminal = out.terminal;
  st.obs = observe(st.next, rng);
  return st;
}

Step NavigationModel::step(const State& s, std::span<const Move> joint, Rng& rng) const {
  return arrive(apply(s, rules::draw_slip(joint[0], robot_dims(), scene_.params.slip_prob, rng)),
                rng);
}

double NavigationModel::log_likelihood(const Observation& o, const State& next) const {
  if (o.terminal != next.terminal) return kImpossibleLogLikelihood;
  const Eigen::Vector3d p = robot_position(next, 0);
  const bool lit = in_landmark(p);
  if (!o.reading) return lit ? kImpossibleLogLikelihood : 0.0;
  if (!lit) return kImpossibleLogLikelihood;
  const Eigen::Vector3d r(o.v[0], o.v[1], o.n > 2 ? o.v[2] : p.z());
  return std::max(kImpossibleLogLikelihood,
                  rules::reading_log_density(r, p, robot_dims(), scene_.params.obs_noise));
}

State NavigationModel::sample_initial(Rng& rng) const {
  const Region& spawn = *spawns_[rng.below(spawns_.size())];
  const double step = scene_.params.step_size;
  Eigen::Vector3d c = spawn.center;
  if (planar_) c.z() = scene_.robot.fixed_z;
  // Points of the spawn region on the lattice through its centre, drawn uniformly by
  // rejection; the centre itself when nothing else fits.
  Eigen::Vector3d reach = spawn.half;
  if (spawn.shape != RegionShape::Box) reach.setConstant(spawn.half.x());
  State s;
  for (int attempt = 0; attempt < 64; ++attempt) {
    Eigen::Vector3d p = c;
    for (int a = 0; a < robot_dims(); ++a) {
      const int k = int(std::floor(reach[a] / step));
      p[a] += step * (int(rng.below(std::uint64_t(2 * k + 1))) - k);
    }
    if (rules::in_any({&spawn}, p, planar_) && free_.valid(p)) {
      set_position(s, p);
      return s;
    }
  }
  set_position(s, c);
  return s;
}

}  // namespace ropras3::planner::scenarios
