#include "planner/solvers/macro_sampler.h"

#include <algorithm>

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
    const double t0 = thread_cpu_seconds();
    SbmpResult r = sbmp_(model_.robot_position(s, i), goals[i], rng, max_steps_, deadline);
    stats.sbmp_seconds += thread_cpu_seconds() - t0;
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
