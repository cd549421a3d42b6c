#include "planner/solvers/macro_sampler.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "planner/cpu_clock.h"

namespace ropras3::planner::solvers {

MacroSampler::MacroSampler(const pomdp::Model& model, const heuristics::TargetSampler& targets,
                           PlanFn sbmp, int max_steps, double contact_prob)
    : model_(model),
      targets_(targets),
      sbmp_(std::move(sbmp)),
      max_steps_(max_steps),
      contact_prob_(contact_prob) {}

MacroAction MacroSampler::random_primitive(Rng& rng) const {
  MacroAction a;
  a.robots = model_.robots();
  for (int i = 0; i < a.robots; ++i)
    a.moves.push_back(Move(rng.below(std::uint64_t(model_.moves_per_robot()))));
  return a;
}

MacroAction MacroSampler::contact_move(Rng& rng) const {
  const MacroAction once = random_primitive(rng);
  MacroAction a;
  a.robots = once.robots;
  for (int k = 0; k < max_steps_; ++k)
    a.moves.insert(a.moves.end(), once.moves.begin(), once.moves.end());
  return a;
}

namespace {

// The standard deviation of robot 0's position along each axis, over the non-terminal states
// (a particle that reached the goal has stopped counting).
std::array<double, 3> axis_spread(const pomdp::Model& model, std::span<const pomdp::State> ss) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sq = Eigen::Vector3d::Zero();
  double n = 0;
  for (const pomdp::State& s : ss) {
    if (s.terminal) continue;
    const Eigen::Vector3d p = model.robot_position(s, 0);
    sum += p;
    sq += p.cwiseProduct(p);
    n += 1;
  }
  std::array<double, 3> sd{0, 0, 0};
  if (n < 2) return sd;
  for (int d = 0; d < 3; ++d) {
    const double mean = sum[d] / n;
    sd[std::size_t(d)] = std::sqrt(std::max(0.0, sq[d] / n - mean * mean));
  }
  return sd;
}

}  // namespace

std::optional<MacroAction> MacroSampler::aimed_push(std::span<const pomdp::State> particles,
                                                    Rng& rng) const {
  if (model_.robots() != 1 || particles.size() < kMinPushParticles) return std::nullopt;
  const double step = model_.params().step_size;
  const std::array<double, 3> before = axis_spread(model_, particles);
  std::optional<MacroAction> best;
  double best_rate = 0;
  std::vector<pomdp::State> run;
  for (int m = 0; m < model_.moves_per_robot(); ++m) {
    const Move move = Move(m);
    const std::size_t axis = std::size_t(move_axis(move));
    if (before[axis] < step) continue;  // already within a step along this axis
    run.assign(particles.begin(), particles.end());
    double narrowest = before[axis];
    int at = 0;
    bool danger = false;
    for (int k = 1; k <= max_steps_ && !danger; ++k) {
      for (pomdp::State& s : run) {
        if (s.terminal) continue;
        const pomdp::Step st = model_.step(s, std::span<const Move>(&move, 1), rng);
        if (st.next.terminal && st.reward < 0) {
          danger = true;
          break;
        }
        s = st.next;
      }
      // The first k that narrows it by a further tenth of a step: slips keep moving the
      // figure a little after every particle has stopped.
      const double sd = axis_spread(model_, run)[axis];
      if (sd < narrowest - 0.1 * step) narrowest = sd, at = k;
    }
    if (danger || at == 0 || narrowest > 0.5 * before[axis]) continue;
    const double rate = (before[axis] - narrowest) / double(at);
    if (rate > best_rate) {
      best_rate = rate;
      best = MacroAction{};
      best->robots = 1;
      best->moves.assign(std::size_t(at), move);
    }
  }
  return best;
}

MacroAction MacroSampler::sample(const pomdp::State& s, double entropy, Rng& rng, PlanStats& stats,
                                 const Deadline& deadline) const {
  // No draw at all when off, so the default's episodes are those of a build without the option.
  if (contact_prob_ > 0 && rng.bernoulli(contact_prob_)) return contact_move(rng);
  const int n = model_.robots();
  std::vector<Eigen::Vector3d> goals;
  targets_.sample(s, entropy, rng, goals);
  std::vector<std::vector<Move>> paths(static_cast<std::size_t>(n));
  std::size_t longest = 0;
  for (int i = 0; i < n; ++i) {
    // The steady clock: the thread CPU clock is a system call (1.2 µs a reading on this VM), and
    // two readings a query were 8 % of a Random3D plan's CPU time at 0.1 s (3,200 queries).
    const double t0 = steady_seconds();
    SbmpResult r = sbmp_(model_.robot_position(s, i), goals[i], rng, max_steps_, deadline);
    stats.sbmp_seconds += steady_seconds() - t0;
    ++stats.sbmp_calls;
    if (!r.solved) ++stats.sbmp_failures;
    if (r.stopped) ++stats.sbmp_stopped;
    auto& p = paths[i];
    if (r.solved) p = std::move(r.action.moves);
    if (int(p.size()) > max_steps_) p.resize(std::size_t(max_steps_));
    if (p.empty()) p.push_back(Move(rng.below(std::uint64_t(model_.moves_per_robot()))));
    longest = std::max(longest, p.size());
  }
  MacroAction a;
  a.robots = n;
  a.moves.resize(longest * std::size_t(n));
  for (int i = 0; i < n; ++i) {
    const auto& p = paths[i];
    for (std::size_t k = 0; k < longest; ++k) {
      Move m;
      if (k < p.size()) {
        m = p[k];
      } else {
        // Back and forth: the reverse of the last move, then the last move, and so on.
        const Move last = p.back();
        const Move back = make_move(move_axis(last), -move_sign(last));
        m = ((k - p.size()) % 2 == 0) ? back : last;
      }
      a.moves[k * std::size_t(n) + std::size_t(i)] = m;
    }
  }
  return a;
}

}  // namespace ropras3::planner::solvers
