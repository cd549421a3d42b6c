// ParticleBelief: the agent's belief as weighted particles (a flat array of States), with the
// Bayes update the episode loop calls after every executed primitive action.
//
// Depletion remedy. An observation no particle explains (MuJoCo's contacts are not the
// model's lattice, so this happens) must not leave an empty or NaN belief:
//  1. likelihoods are floored at Model::kImpossibleLogLikelihood (e^-30), so "impossible"
//     only down-weights, and the posterior keeps the least inconsistent particles;
//  2. weights live in log space and are normalised by their maximum (no underflow);
//  3. when the best particle's log-likelihood is at that floor and the observation carries a
//     reading, a share `reinvigorate_fraction` of the particles is replaced by states centred
//     on the reading (the model's condition() plus reading noise, kept only where free); so it
//     is when the motion is noise-free (Model::noise_free_motion) and the reading leaves fewer
//     than `collapse_ess` of the particle count as the effective number of distinct states
//     (distinct_effective_size; a thousand copies of one point are one): there the copies of the
//     one or two particles that explained it would never spread again, and the belief would sit for
//     the rest of the episode on a point a few reading deviations from the truth (a Light-Dark
//     episode whose start lay 3.3 deviations out believed itself at the goal, 0.7 m off, and
//     timed out);
//  4. systematic resampling whenever the effective sample size drops below `resample_ess`
//     of the particle count.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "planner/moves.h"
#include "planner/pomdp/model.h"
#include "planner/pomdp/state.h"
#include "planner/random.h"

namespace ropras3::planner::pomdp {

struct BeliefSummary {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();    // of Model::uncertain_position
  Eigen::Vector3d spread = Eigen::Vector3d::Zero();  // per-axis standard deviation
  double entropy = 0;                                // normalised, in [0, 1]
  double uncertainty = 0;                            // Uncertainty{} (spread), in [0, 1]
  double ess = 0;                                    // effective sample size
  double terminal_mass = 0;                          // weight of terminal particles
};

struct UpdateReport {
  double max_log_likelihood = 0;
  bool reinvigorated = false;
  bool resampled = false;
};

class ParticleBelief {
 public:
  ParticleBelief() = default;
  // Equal weights. Throws std::invalid_argument when empty.
  explicit ParticleBelief(std::vector<State> particles);
  // n draws from model.sample_initial.
  static ParticleBelief initial(const Model& model, std::size_t n, Rng& rng);

  std::size_t size() const { return particles_.size(); }
  const State& particle(std::size_t i) const { return particles_[i]; }
  double weight(std::size_t i) const { return weights_[i]; }  // normalised
  std::span<const State> particles() const { return particles_; }
  std::span<const double> weights() const { return weights_; }
  // A particle drawn in proportion to its weight (O(log n)).
  const State& sample(Rng& rng) const;

  // Bayes update for the executed joint primitive action and the observation then received:
  // propagate each particle through the model's transition, condition() it on the fully
  // observed part, weight by the likelihood, then apply the depletion remedy (above).
  UpdateReport update(const Model& model, std::span<const Move> joint, const Observation& o,
                      Rng& rng);
  // Systematic resampling to the same size, equal weights.
  void resample(Rng& rng);
  double effective_sample_size() const;
  // The effective sample size with the copies of one state counted as one particle (their
  // weights summed): how many different states the belief really holds.
  double distinct_effective_size(const Model& model) const;
  // Entropy of the histogram of uncertain_position over cells of `cell` (default: the step
  // size), divided by its largest possible value log(min(n, cells)): 0 when the belief sits
  // in one cell, 1 when every particle has a cell of its own.
  double normalized_entropy(const Model& model, double cell = 0) const;
  BeliefSummary summary(const Model& model) const;

  double resample_ess = 0.5;
  double reinvigorate_fraction = 0.5;
  double collapse_ess = 0.01;  // of the particle count, in distinct states; noise-free motion only

 private:
  void set_log_weights(std::span<const double> logw);
  void rebuild_cdf();
  std::vector<State> particles_;
  std::vector<double> weights_;
  std::vector<double> cdf_;
};

// The belief's probability that the joint primitive actions `moves` (robots() moves each, in
// order) end the episode with a loss (a terminal step rewarded below the step reward: a danger
// zone, not the horizon's end), estimated by running every particle through them once with
// `rng`'s draws (slips included). What an executor checks before each move of a macro action
// planned for an older belief (sim/experiment/episode.cc's replan_risk).
double loss_probability(const Model& model, const ParticleBelief& belief,
                        std::span<const Move> moves, Rng& rng);

// The normalised entropy of a particle set with the given weights (empty weights: equal),
// as ParticleBelief::normalized_entropy; used for the particles of tree nodes too.
double normalized_entropy(const Model& model, std::span<const State> particles,
                          std::span<const double> weights, double cell);

// How unsure a particle set is of Model::uncertain_position, in [0, 1]: the H of the entropy
// sampling heuristic (goal targets with probability 1 - H) and of the leaf entropy weight.
//
//  Spread (the default): the weighted mean distance of the particles from their coordinate-wise
//    weighted median, divided by `radius` and capped at 1. A belief inside one landmark-sized
//    patch is near 0; one split between two spawns 40 m apart is 1, and so is one smeared over
//    a hall. A few far outliers add only their share of the mass times their distance.
//  Entropy: the normalised histogram entropy above (log(min(particles, cells)) as its scale).
//    Kept for comparison: it calls two distant equal modes 0.1 (one bit against ~7 nats),
//    which sends nine proposals in ten to the goal while the agent does not know which way
//    the goal is.
struct Uncertainty {
  enum class Measure { Spread, Entropy };
  Measure measure = Measure::Spread;
  double radius = 2.0;  // Spread: the distance counted as fully unsure (default: 2 steps)
  double operator()(const Model& model, std::span<const State> particles,
                    std::span<const double> weights = {}) const;
  // The default for a model: Spread with radius = the world's `localisation_radius`
  // (params.extra), else the model's default_localisation_radius().
  static Uncertainty for_model(const Model& model);
};

}  // namespace ropras3::planner::pomdp
