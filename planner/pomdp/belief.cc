#include "planner/pomdp/belief.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace ropras3::planner::pomdp {

ParticleBelief::ParticleBelief(std::vector<State> particles) : particles_(std::move(particles)) {
  if (particles_.empty()) throw std::invalid_argument("ParticleBelief: no particles");
  weights_.assign(particles_.size(), 1.0 / double(particles_.size()));
  rebuild_cdf();
}

ParticleBelief ParticleBelief::initial(const Model& model, std::size_t n, Rng& rng) {
  if (n == 0) throw std::invalid_argument("ParticleBelief::initial: particle count must be > 0");
  std::vector<State> ps;
  ps.reserve(n);
  for (std::size_t i = 0; i < n; ++i) ps.push_back(model.sample_initial(rng));
  return ParticleBelief(std::move(ps));
}

void ParticleBelief::rebuild_cdf() {
  cdf_.resize(weights_.size());
  double acc = 0;
  for (std::size_t i = 0; i < weights_.size(); ++i) cdf_[i] = (acc += weights_[i]);
  if (!cdf_.empty()) cdf_.back() = 1.0;
}

const State& ParticleBelief::sample(Rng& rng) const {
  const double u = rng.uniform();
  const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), u);
  const std::size_t i = std::min<std::size_t>(std::size_t(it - cdf_.begin()), size() - 1);
  return particles_[i];
}

void ParticleBelief::set_log_weights(std::span<const double> logw) {
  const double m = *std::max_element(logw.begin(), logw.end());
  double total = 0;
  for (std::size_t i = 0; i < logw.size(); ++i) total += (weights_[i] = std::exp(logw[i] - m));
  for (double& w : weights_) w /= total;
  rebuild_cdf();
}

UpdateReport ParticleBelief::update(const Model& model, std::span<const Move> joint,
                                    const Observation& o, Rng& rng) {
  UpdateReport report;
  const std::size_t n = size();
  std::vector<double> logw(n);
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    State& s = particles_[i];
    if (!s.terminal) s = model.transition(s, joint, rng);
    model.condition(s, o);
    const double ll = model.log_likelihood(o, s);
    best = std::max(best, ll);
    logw[i] = std::log(std::max(weights_[i], 1e-300)) + ll;
  }
  report.max_log_likelihood = best;
  set_log_weights(logw);

  const bool unexplained = best <= Model::kImpossibleLogLikelihood + 1e-9;
  const bool collapsed = o.reading && model.noise_free_motion() &&
                         distinct_effective_size(model) < collapse_ess * double(n);
  if (o.reading && (unexplained || collapsed)) {
    // No particle explains the reading, or too few to ever spread again: re-seed a share of
    // them around it. A particle is copied, conditioned, and its uncertain position moved to
    // the reading plus noise.
    resample(rng);
    const std::size_t k = std::size_t(reinvigorate_fraction * double(n));
    for (std::size_t j = 0; j < k; ++j) {
      State candidate = particles_[rng.below(n)];
      // The observation says whether the run goes on; a copy of a particle that ended (a
      // capture the belief predicted and the truth did not make) must not carry that over,
      // or no candidate could explain the reading and the belief would stay ended for good.
      candidate.terminal = o.terminal;
      model.reseed(candidate, o, rng);
      if (model.log_likelihood(o, candidate) > Model::kImpossibleLogLikelihood)
        particles_[rng.below(n)] = candidate;
    }
    report.reinvigorated = true;
    report.resampled = true;
    return report;
  }
  if (effective_sample_size() < resample_ess * double(n)) {
    resample(rng);
    report.resampled = true;
  }
  return report;
}

void ParticleBelief::resample(Rng& rng) {
  const std::size_t n = size();
  std::vector<State> out;
  out.reserve(n);
  const double step = 1.0 / double(n);
  double u = rng.uniform() * step;
  std::size_t i = 0;
  for (std::size_t j = 0; j < n; ++j, u += step) {
    while (i + 1 < n && cdf_[i] < u) ++i;
    out.push_back(particles_[i]);
  }
  particles_.swap(out);
  weights_.assign(n, step);
  rebuild_cdf();
}

double ParticleBelief::distinct_effective_size(const Model& model) const {
  // Copies of one state count once: their weights are summed before the squares. Keyed on
  // the bits of the state's coordinates, exact duplicates being what resampling makes.
  std::unordered_map<std::uint64_t, double> mass;
  mass.reserve(particles_.size());
  const int dims = model.state_dims();
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    std::uint64_t h = particles_[i].terminal ? 0x9e3779b97f4a7c15ULL : 0x2545f4914f6cdd1dULL;
    for (int a = 0; a < dims; ++a) {
      std::uint64_t bits;
      std::memcpy(&bits, &particles_[i].x[std::size_t(a)], sizeof bits);
      h = (h ^ bits) * 0x100000001b3ULL + (h >> 29);
    }
    mass[h] += weights_[i];
  }
  double s2 = 0;
  for (const auto& [key, w] : mass) s2 += w * w;
  return s2 > 0 ? 1.0 / s2 : 0.0;
}

double ParticleBelief::effective_sample_size() const {
  double s2 = 0;
  for (double w : weights_) s2 += w * w;
  return s2 > 0 ? 1.0 / s2 : 0.0;
}

double loss_probability(const Model& model, const ParticleBelief& belief,
                        std::span<const Move> moves, Rng& rng) {
  const std::size_t n = std::size_t(model.robots());
  if (n == 0 || moves.size() % n != 0)
    throw std::invalid_argument("loss_probability: moves must be whole joint actions");
  double p = 0;
  for (std::size_t i = 0; i < belief.size(); ++i) {
    State s = belief.particle(i);
    for (std::size_t k = 0; k < moves.size() && !s.terminal; k += n) {
      const Step step = model.step(s, moves.subspan(k, n), rng);
      // Below the step's own cost: a penalty, not the horizon's end (which costs one step).
      if (step.next.terminal && step.reward < model.params().step_reward - 1e-9)
        p += belief.weight(i);
      s = step.next;
    }
  }
  return p;
}

double normalized_entropy(const Model& model, std::span<const State> particles,
                          std::span<const double> weights, double cell) {
  const std::size_t n = particles.size();
  if (n < 2) return 0;
  if (!(cell > 0)) cell = model.params().step_size;
  std::unordered_map<std::uint64_t, double> hist;
  hist.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p = model.uncertain_position(particles[i]);
    std::uint64_t h = 0;
    for (int a = 0; a < 3; ++a)
      h = mix_key(h, std::uint64_t(std::llround(std::floor(p[a] / cell))));
    hist[h] += weights.empty() ? 1.0 / double(n) : weights[i];
  }
  const Eigen::Vector3d extent = model.scene().bounds.hi - model.scene().bounds.lo;
  double cells = 1;
  for (int a = 0; a < (model.robot_dims() == 2 && model.robots() == 1 ? 2 : 3); ++a)
    cells *= std::max(1.0, std::ceil(extent[a] / cell));
  const double hmax = std::log(std::min(double(n), cells));
  if (hmax <= 0) return 0;
  double h = 0;
  for (const auto& [key, w] : hist)
    if (w > 0) h -= w * std::log(w);
  return std::clamp(h / hmax, 0.0, 1.0);
}

double Uncertainty::operator()(const Model& model, std::span<const State> particles,
                               std::span<const double> weights) const {
  const std::size_t n = particles.size();
  if (n < 2) return 0;
  if (measure == Measure::Entropy) return normalized_entropy(model, particles, weights, 0);
  const int axes = model.robot_dims() == 2 && model.robots() == 1 ? 2 : 3;
  std::vector<Eigen::Vector3d> p(n);
  std::vector<double> w(n, 1.0 / double(n));
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    p[i] = model.uncertain_position(particles[i]);
    if (!weights.empty()) w[i] = weights[i];
    total += w[i];
  }
  if (!(total > 0)) return 0;
  // Coordinate-wise weighted median: the first value whose cumulative weight reaches half.
  Eigen::Vector3d median = Eigen::Vector3d::Zero();
  std::vector<std::size_t> order(n);
  for (int a = 0; a < axes; ++a) {
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t i, std::size_t j) { return p[i][a] < p[j][a]; });
    double acc = 0;
    for (std::size_t i : order) {
      acc += w[i];
      if (acc >= 0.5 * total) {
        median[a] = p[i][a];
        break;
      }
    }
  }
  double mean_distance = 0;
  for (std::size_t i = 0; i < n; ++i) mean_distance += w[i] * (p[i] - median).head(axes).norm();
  mean_distance /= total;
  return radius > 0 ? std::min(1.0, mean_distance / radius) : (mean_distance > 0 ? 1.0 : 0.0);
}

Uncertainty Uncertainty::for_model(const Model& model) {
  Uncertainty u;
  u.radius = model.params().extra_or("localisation_radius", model.default_localisation_radius(),
                                     1e-9, std::numeric_limits<double>::infinity());
  return u;
}

double ParticleBelief::normalized_entropy(const Model& model, double cell) const {
  return pomdp::normalized_entropy(model, particles_, weights_, cell);
}

BeliefSummary ParticleBelief::summary(const Model& model) const {
  BeliefSummary s;
  Eigen::Vector3d m2 = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < size(); ++i) {
    const Eigen::Vector3d p = model.uncertain_position(particles_[i]);
    s.mean += weights_[i] * p;
    m2 += weights_[i] * p.cwiseProduct(p);
    if (particles_[i].terminal) s.terminal_mass += weights_[i];
  }
  s.spread = (m2 - s.mean.cwiseProduct(s.mean)).cwiseMax(0.0).cwiseSqrt();
  s.entropy = normalized_entropy(model);
  s.uncertainty = Uncertainty::for_model(model)(model, particles_, weights_);
  s.ess = effective_sample_size();
  return s;
}

}  // namespace ropras3::planner::pomdp
