#include "planner/scenarios/dronetag_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace ropras3::planner::scenarios {

DroneTagModel::DroneTagModel(const Scene& scene, FreeSpace free)
    : Model(scene), free_(std::move(free)), rules_(rules::DroneTagRules::from_scene(scene)) {
  if (scene_.robot.dims != 3 || scene_.robot.count < 1 || scene_.robot.count > 4)
    throw std::invalid_argument(fmt::format(
        "dronetag: needs robot.dims 3 and robot.count 1..4, the scene has dims {} count {}",
        scene_.robot.dims, scene_.robot.count));
  if (!free_.step_valid || !free_.valid)
    throw std::invalid_argument("dronetag: the FreeSpace needs valid and step_valid");
  for (const DroneStart& s : scenarios::drone_starts(scene_)) starts_.push_back(s.at);
}

std::vector<DroneStart> drone_starts(const Scene& scene) {
  auto spawns = scene.regions_of(RegionKind::Spawn);
  std::sort(spawns.begin(), spawns.end(),
            [](const Region* a, const Region* b) { return a->name < b->name; });
  const Eigen::Vector3d c = 0.5 * (scene.bounds.lo + scene.bounds.hi);
  const int n = scene.robot.count;
  std::vector<DroneStart> out;
  for (int i = 0; i < n; ++i) {
    if (int(spawns.size()) >= n)
      out.push_back({spawns[std::size_t(i)]->center, spawns[std::size_t(i)]->name});
    else
      out.push_back({c + Eigen::Vector3d((i % 2 ? 0.75 : -0.75), (i / 2 ? 0.75 : -0.75), 0), ""});
  }
  return out;
}

void DroneTagModel::set_drone_starts(const std::vector<Eigen::Vector3d>& starts) {
  if (int(starts.size()) != robots())
    throw std::invalid_argument(
        fmt::format("dronetag: {} drone starts given for {} drones", starts.size(), robots()));
  starts_ = starts;
}

Eigen::Vector3d DroneTagModel::robot_position(const State& s, int r) const {
  return {s.x[3 * r], s.x[3 * r + 1], s.x[3 * r + 2]};
}

Eigen::Vector3d DroneTagModel::target_position(const State& s) const {
  const int o = 3 * robots();
  return {s.x[o], s.x[o + 1], s.x[o + 2]};
}

Step DroneTagModel::step(const State& s, std::span<const Move> joint, Rng& rng) const {
  State next = s;
  std::array<Eigen::Vector3d, 4> drones;
  const int n = robots();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d from = robot_position(s, i);
    const Eigen::Vector3d to = from + move_delta(joint[i], rules_.step);
    drones[i] = free_.step_valid(from, to) ? to : from;
    for (int a = 0; a < 3; ++a) next.x[3 * i + a] = drones[i][a];
  }
  const std::span<const Eigen::Vector3d> team(drones.data(), std::size_t(n));
  const Eigen::Vector3d target =
      rules::target_step(rules_, target_position(s), team, rng, free_.valid);
  for (int a = 0; a < 3; ++a) next.x[3 * n + a] = target[a];
  next.t = s.t + 1;
  return arrive(next, rng);
}

Step DroneTagModel::arrive(const State& next, Rng& rng) const {
  Step st;
  st.next = next;
  const int n = robots();
  std::array<Eigen::Vector3d, 4> drones;
  for (int i = 0; i < n; ++i) drones[i] = robot_position(next, i);
  const std::span<const Eigen::Vector3d> team(drones.data(), std::size_t(n));
  const Eigen::Vector3d target = target_position(next);
  st.reward = scene_.params.step_reward;
  if (rules::target_captured(rules_, team, target)) {
    st.reward += rules_.capture_reward;
    st.next.terminal = true;
  } else if (next.t >= scene_.params.max_steps) {
    st.next.terminal = true;
  }
  Observation& o = st.obs;
  o.terminal = st.next.terminal;
  for (int i = 0; i < 3 * n; ++i) o.v[i] = next.x[i];
  o.n = std::uint8_t(3 * n);
  if (rules::target_sensed(rules_, team, target)) {
    const Eigen::Vector3d r = rules::noisy_reading(target, 3, rules_.reading_sd, rng);
    o.reading = true;
    for (int a = 0; a < 3; ++a) o.v[3 * n + a] = r[a];
    o.n = std::uint8_t(3 * n + 3);
  }
  return st;
}

double DroneTagModel::log_likelihood(const Observation& o, const State& next) const {
  if (o.terminal != next.terminal) return kImpossibleLogLikelihood;
  const int n = robots();
  std::array<Eigen::Vector3d, 4> drones;
  for (int i = 0; i < n; ++i) drones[i] = robot_position(next, i);
  const Eigen::Vector3d target = target_position(next);
  const bool sensed =
      rules::target_sensed(rules_, std::span<const Eigen::Vector3d>(drones.data(), n), target);
  if (o.reading != sensed) return kImpossibleLogLikelihood;
  if (!o.reading) return 0.0;
  const Eigen::Vector3d r(o.v[3 * n], o.v[3 * n + 1], o.v[3 * n + 2]);
  return std::max(kImpossibleLogLikelihood,
                  rules::reading_log_density(r, target, 3, rules_.reading_sd));
}

void DroneTagModel::condition(State& s, const Observation& o) const {
  if (o.n < 3 * robots()) return;
  for (int i = 0; i < 3 * robots(); ++i) s.x[i] = o.v[i];
}

void DroneTagModel::reseed(State& s, const Observation& o, Rng& rng) const {
  condition(s, o);
  const int off = 3 * robots();
  if (!o.reading) return;
  for (int a = 0; a < 3; ++a) s.x[off + a] = o.v[off + a] + rng.normal(0, rules_.reading_sd);
}

State DroneTagModel::sample_initial(Rng& rng) const {
  State s;
  const int n = robots();
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) s.x[3 * i + a] = starts_[i][a];
  const auto& b = scene_.bounds;
  Eigen::Vector3d t;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    t = {rng.uniform(b.lo.x(), b.hi.x()), rng.uniform(b.lo.y(), b.hi.y()),
         rng.uniform(b.lo.z(), b.hi.z())};
    if (free_.valid(t)) break;
  }
  for (int a = 0; a < 3; ++a) s.x[3 * n + a] = t[a];
  return s;
}

bool DroneTagModel::interception_point(const State& s, Eigen::Vector3d& out) const {
  // The target flies straight away from the nearest drone (rules::target_step) until it
  // crosses the boundary and comes back in on the other side; a drone waiting a few steps in
  // from there meets it head on, which the chaser alone never does (it flies as fast).
  const int n = robots();
  std::array<Eigen::Vector3d, 4> drones;
  for (int i = 0; i < n; ++i) drones[i] = robot_position(s, i);
  const Eigen::Vector3d target = target_position(s);
  const auto [chaser, dist] =
      rules::closest_drone(std::span<const Eigen::Vector3d>(drones.data(), n), target);
  if (chaser < 0 || dist <= 0) return false;
  const Eigen::Vector3d away = (target - drones[chaser]) / dist;
  // No flight is longer than the box's diagonal before it crosses a side.
  const auto& b = rules_.bounds;
  const int longest = int(std::ceil((b.hi - b.lo).head<2>().norm() / rules_.step));
  for (int t = 1; t <= longest; ++t)
    if (rules::flight_wrapped(rules_, target, away, t)) {
      out = rules::flight_point(rules_, target, away, t + 2);  // two steps in from the side
      return free_.valid(out);
    }
  return false;
}

ObsKey DroneTagModel::key(const Observation& o) const {
  ObsKey h = o.terminal ? 0x7e3a11ULL : 0x51ULL;
  if (!o.reading) return h;
  const int off = 3 * robots();
  for (int a = 0; a < 3; ++a)
    h = pomdp::mix_key(
        h, std::uint64_t(std::llround((o.v[off + a] - key_origin_[a]) / obs_resolution_)));
  return h;
}

}  // namespace ropras3::planner::scenarios
