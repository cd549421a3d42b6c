#include "sim/experiment/batch.h"

#include <fmt/format.h>

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "sim/experiment/progress.h"
#include "sim/experiment/results.h"
#include "sim/experiment/run_identity.h"
#include "sim/scenarios/scenario.h"
#include "sim/world/mujoco_errors.h"
#include "sim/world/world.h"

namespace ropras3::sim::experiment {
using nlohmann::json;

json batch_identity(const BatchSettings& s) {
  json budget = s.episode.budget.simulations > 0 ? json{{"sims", s.episode.budget.simulations}}
                                                 : json{{"seconds", s.episode.budget.seconds}};
  json id = {
      {"world", s.world},
      {"planner", s.episode.planner},
      {"heuristic", s.episode.heuristic.empty() ? std::string("default") : s.episode.heuristic},
      {"budget", budget},
      {"seed", s.seed},
      {"particles", s.episode.particles},
      {"epsilon", s.episode.epsilon},
      {"max_plans", s.episode.max_plans}};
  if (!s.world_hash.empty()) id["world_hash"] = s.world_hash;
  if (!s.overrides.empty()) id["set"] = s.overrides;
  return id;
}

namespace {

// Every default named, so that the run's identity says what was run: the episode resolves
// each the same way (episode.cc), so naming them changes no episode.
BatchSettings resolved(BatchSettings s, const world::World& world) {
  if (s.episode.budget.seconds <= 0 && s.episode.budget.simulations <= 0)
    s.episode.budget = planner::solvers::Budget::time(scenarios::plan_seconds(world));
  if (s.episode.heuristic.empty())
    s.episode.heuristic = scenarios::of(world).planning().default_heuristic();
  if (s.episode.max_plans < 0)
    s.episode.max_plans = world::naming_file(
        world, [&] { return int(world.params().extra_or("max_plans", 0, 0, 1e9, true)); });
  s.world_hash = model_hash(world.model());
  return s;
}

}  // namespace

Batch::Batch(BatchSettings settings)
    : world_(world::World::load(settings.world, settings.overrides)),
      settings_(resolved(std::move(settings), world_)) {}

BatchSummary run_batch(const BatchSettings& settings, const HooksFor& hooks_for) {
  return Batch(settings).run(hooks_for);
}

BatchSummary Batch::run(const HooksFor& hooks_for) const {
  const BatchSettings& s = settings_;
  const world::World& world = world_;
  const WorldPlanning planning(world);
  check_planning_entries(world, planning);  // before the results file is touched
  ResultsFile results(s.out, batch_identity(s));

  std::vector<int> chosen = s.only_episodes;
  if (chosen.empty())
    for (int k = 0; k < s.episodes; ++k) chosen.push_back(k);
  std::vector<int> pending;
  for (int k : chosen)
    if (!results.done().count(k)) pending.push_back(k);
  BatchSummary summary;
  summary.skipped = int(chosen.size() - pending.size());

  Progress progress(int(chosen.size()), summary.skipped, stderr);
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::exception_ptr failure;
  std::atomic<bool> stop{false};

  auto worker = [&] {
    while (!stop) {
      const std::size_t i = next++;
      if (i >= pending.size()) return;
      const int k = pending[i];
      try {
        json extra = json::object();
        EpisodeHooks hooks = hooks_for ? hooks_for(k, extra) : EpisodeHooks{};
        if (s.progress) {
          // The progress line moves at every planning call, so a long episode shows it runs.
          hooks.on_step = [&progress, k, plans = 0, inner = std::move(hooks.on_step)](
                              const mjModel* m, mjData* d, const StepRecord& step) mutable {
            if (inner) inner(m, d, step);
            if (step.plan) progress.planned(k, ++plans, step.t + 1);
          };
        }
        json rec = to_json(run_episode(world, planning, s.episode, episode_seed(s.seed, k), hooks));
        rec["episode"] = k;
        for (auto& [key, v] : extra.items()) rec[key] = v;
        const bool success = rec.value("success", false);
        const double reward = rec.value("total_reward", 0.0);
        results.append(rec);
        std::lock_guard lock(mutex);
        ++summary.ran;
        summary.successes += success ? 1 : 0;
        if (s.progress) progress.episode_done(k, success, reward);
      } catch (const world::MujocoError& e) {
        // MuJoCo's messages know no file: say which world and episode it was.
        std::lock_guard lock(mutex);
        if (!failure)
          failure = std::make_exception_ptr(std::runtime_error(
              fmt::format("{}: episode {}: {}", s.world, k, world::naming_size_setting(e.what()))));
        stop = true;
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        stop = true;
      }
    }
  };
  const int jobs = std::max(1, std::min<int>(s.jobs, int(pending.size())));
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (s.progress) progress.finish();
  if (failure) std::rethrow_exception(failure);
  summary.records = read_results(s.out);
  return summary;
}

}  // namespace ropras3::sim::experiment
