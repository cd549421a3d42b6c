#include "planner/heuristics/targets.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <optional>
#include <stdexcept>

#include "planner/pomdp/rules.h"

namespace ropras3::planner::heuristics {

const std::vector<std::string>& TargetSampler::kinds() {
  static const std::vector<std::string> k{"uniform", "distance", "entropy", "drone"};
  return k;
}

TargetSampler::TargetSampler(const pomdp::Model& model, pomdp::FreeSpace free, std::string kind,
                             TargetOptions options)
    : model_(model),
      free_(std::move(free)),
      kind_(std::move(kind)),
      options_(options),
      planar_(model.robot_dims() == 2) {
  const auto& k = kinds();
  if (std::find(k.begin(), k.end(), kind_) == k.end())
    throw std::invalid_argument(fmt::format(
        "unknown sampling heuristic \"{}\" (valid: uniform, distance, entropy, drone)", kind_));
  if (kind_ == "drone" && !model.tracks_target())
    throw std::invalid_argument(
        fmt::format("sampling heuristic \"drone\" needs a scenario with a target to chase, not {}",
                    model.name()));
  goals_ = model.scene().regions_of(RegionKind::Goal);
  for (RegionKind kk : {RegionKind::Landmark, RegionKind::Light})
    for (const Region* r : model.scene().regions_of(kk)) informative_.push_back(r);
  if (goals_.empty() && kind_ != "drone")
    throw std::invalid_argument("sampling heuristic: the scene has no goal region");
  if (!free_.valid) throw std::invalid_argument("sampling heuristic: FreeSpace needs valid");
  // One free point per region, found once (a fixed probe stream, so every solver agrees): the
  // fallback when a draw finds none. An informative region without any free point (a landmark
  // buried in an obstacle, or inside the danger keep-out) is dropped: aiming at its centre made
  // every query to it an invalid-goal failure of the reference policy.
  auto probe = [&](const Region& r, std::uint64_t i) -> std::optional<Eigen::Vector3d> {
    Rng rng(0x7a26e7 + i);
    for (int attempt = 0; attempt < 512; ++attempt) {
      const Eigen::Vector3d p = draw_in(r, rng);
      if (free_.valid(p)) return p;
    }
    return std::nullopt;
  };
  std::uint64_t i = 0;
  for (const Region* g : goals_) {
    const auto p = probe(*g, i++);
    anchors_[g] = p ? *p : centre_of(*g);
  }
  std::vector<const Region*> kept;
  for (const Region* r : informative_)
    if (const auto p = probe(*r, i++)) {
      anchors_[r] = *p;
      kept.push_back(r);
    }
  informative_ = std::move(kept);
}

Eigen::Vector3d TargetSampler::centre_of(const Region& r) const {
  Eigen::Vector3d c = r.center;
  if (planar_) c.z() = model_.scene().robot.fixed_z;
  return c;
}

Eigen::Vector3d TargetSampler::draw_in(const Region& r, Rng& rng) const {
  const Bounds& b = model_.scene().bounds;
  auto draw = [&] {
    Eigen::Vector3d local = Eigen::Vector3d::Zero();
    switch (r.shape) {
      case RegionShape::Box:
        for (int a = 0; a < 3; ++a) local[a] = rng.uniform(-r.half[a], r.half[a]);
        break;
      case RegionShape::Sphere: {
        // A ball, or in 2-D the disc it cuts at the robot's height.
        const int axes = planar_ ? 2 : 3;
        do {
          for (int a = 0; a < axes; ++a) local[a] = rng.uniform(-r.half.x(), r.half.x());
        } while (local.squaredNorm() > r.half.x() * r.half.x());
        break;
      }
      case RegionShape::Cylinder:
        do {
          local.x() = rng.uniform(-r.half.x(), r.half.x());
          local.y() = rng.uniform(-r.half.x(), r.half.x());
        } while (local.head<2>().squaredNorm() > r.half.x() * r.half.x());
        local.z() = rng.uniform(-r.half.z(), r.half.z());
        break;
    }
    Eigen::Vector3d p = r.center + r.rot * local;
    p = p.cwiseMax(b.lo).cwiseMin(b.hi);
    if (planar_) p.z() = model_.scene().robot.fixed_z;
    return p;
  };
  return draw();
}

Eigen::Vector3d TargetSampler::point_in(const Region& r, Rng& rng) const {
  for (int attempt = 0; attempt < 32; ++attempt) {
    const Eigen::Vector3d p = draw_in(r, rng);
    if (free_.valid(p)) return p;
  }
  const auto it = anchors_.find(&r);
  return it != anchors_.end() ? it->second : centre_of(r);
}

Eigen::Vector3d TargetSampler::free_point(Rng& rng) const {
  const Bounds& b = model_.scene().bounds;
  Eigen::Vector3d p = 0.5 * (b.lo + b.hi);
  for (int attempt = 0; attempt < 256; ++attempt) {
    for (int a = 0; a < 3; ++a) p[a] = rng.uniform(b.lo[a], b.hi[a]);
    if (planar_) p.z() = model_.scene().robot.fixed_z;
    if (free_.valid(p)) return p;
  }
  return p;
}

const Region& TargetSampler::informative_by_distance(const Eigen::Vector3d& p, Rng& rng) const {
  const double step = model_.params().step_size;
  double total = 0;
  std::vector<double> w(informative_.size());
  for (std::size_t i = 0; i < w.size(); ++i)
    total += (w[i] = 1.0 / (pomdp::rules::distance_to(*informative_[i], p, planar_) + step));
  double u = rng.uniform() * total;
  for (std::size_t i = 0; i < w.size(); ++i)
    if ((u -= w[i]) <= 0) return *informative_[i];
  return *informative_.back();
}

Eigen::Vector3d TargetSampler::goal_or_informative(const Eigen::Vector3d& p, double goal_prob,
                                                   bool by_dist, Rng& rng) const {
  if (informative_.empty() || rng.bernoulli(goal_prob))
    return point_in(*goals_[rng.below(goals_.size())], rng);
  const Region& r =
      by_dist ? informative_by_distance(p, rng) : *informative_[rng.below(informative_.size())];
  return point_in(r, rng);
}

void TargetSampler::sample(const pomdp::State& s, double entropy, Rng& rng,
                           std::vector<Eigen::Vector3d>& targets) const {
  const int n = model_.robots();
  targets.resize(std::size_t(n));
  if (options_.epsilon > 0 && rng.bernoulli(options_.epsilon)) {
    for (auto& t : targets) t = free_point(rng);
    return;
  }
  if (kind_ == "drone") {
    const Eigen::Vector3d target = model_.uncertain_position(s);  // the target's
    int nearest = 0;
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
      const double d = (model_.robot_position(s, i) - target).norm();
      if (d < best) best = d, nearest = i;
    }
    for (int i = 0; i < n; ++i) targets[i] = i == nearest ? target : free_point(rng);
    Eigen::Vector3d wait;
    if (n > 1 && options_.intercept_prob > 0 && rng.bernoulli(options_.intercept_prob) &&
        model_.interception_point(s, wait)) {
      int waiter = -1;
      double closest = std::numeric_limits<double>::infinity();
      for (int i = 0; i < n; ++i) {
        const double d = (model_.robot_position(s, i) - wait).norm();
        if (i != nearest && d < closest) closest = d, waiter = i;
      }
      targets[std::size_t(waiter)] = wait;
    }
    return;
  }
  const Eigen::Vector3d p = model_.robot_position(s, 0);
  if (kind_ == "uniform") targets[0] = goal_or_informative(p, options_.goal_prob, false, rng);
  if (kind_ == "distance") targets[0] = goal_or_informative(p, options_.goal_prob, true, rng);
  if (kind_ == "entropy")
    targets[0] = goal_or_informative(p, 1.0 - std::clamp(entropy, 0.0, 1.0), true, rng);
}

}  // namespace ropras3::planner::heuristics
