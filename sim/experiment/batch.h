// Runs the episodes of one experiment (one world, planner, heuristic, budget, base seed) in
// parallel threads, appending each record to the results file as it ends and skipping the
// episodes the file already holds (resume).
#pragma once

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/experiment/episode.h"
#include "sim/world/world.h"

namespace ropras3::sim::experiment {

struct BatchSettings {
  std::string world;  // path of the MJCF file
  // Optional <custom> entries set for this run (World::load's overrides; `ropras3 run --set`).
  std::map<std::string, double> overrides;
  EpisodeSettings episode;
  int episodes = 1;
  // Non-empty: run only these of the episodes 0 … episodes-1 (one shard of a suite, whose other
  // episodes run elsewhere under the same identity); empty: all of them.
  std::vector<int> only_episodes;
  std::uint64_t seed = 1;
  int jobs = 1;
  std::string out;  // results file (JSON lines)
  bool progress = true;
  // The compiled world's fingerprint (run_identity.h: model_hash), filled in by Batch.
  std::string world_hash;
};

// The identity every record of the batch carries (see ResultsFile). A non-zero epsilon is part
// of it (the ε ablation's rows differ only there); zero leaves it out, as before ε was recorded.
nlohmann::json batch_identity(const BatchSettings& settings);

struct BatchSummary {
  int ran = 0, skipped = 0, successes = 0;
  std::vector<nlohmann::json> records;  // all records of the file, old and new
};

// Per-episode hooks (a recorder for episode k, say); may be empty.
using HooksFor = std::function<EpisodeHooks(int episode, nlohmann::json& record_extra)>;

// One batch with its world loaded and its defaults resolved: a budget left unset (no seconds,
// no simulations) becomes the world's planning time (scenarios::plan_seconds).
class Batch {
 public:
  // Throws what loading the world throws, and std::invalid_argument for a bad world entry.
  explicit Batch(BatchSettings settings);
  const BatchSettings& settings() const { return settings_; }
  const world::World& world() const { return world_; }

  // Throws what opening the results file throws; an episode that fails stops the batch after
  // the episodes in flight end (their records are kept) and rethrows.
  BatchSummary run(const HooksFor& hooks_for = {}) const;

 private:
  world::World world_;  // before settings_: resolving them reads it
  BatchSettings settings_;
};

// Batch(settings).run(hooks_for).
BatchSummary run_batch(const BatchSettings& settings, const HooksFor& hooks_for = {});

}  // namespace ropras3::sim::experiment
