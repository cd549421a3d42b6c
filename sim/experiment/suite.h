// Suites: a named set of runs (world × planner × heuristic × budget × ε, each a Batch) defined
// in a committed JSON file (bench/suites/NAME.json), so a paper table is one command
// (`ropras3 bench --suite NAME`) instead of dozens of hand-typed `ropras3 run`s.
//
// Every run of a suite uses the suite's base seed, so episode k of every planner in a cell
// starts from the same state and sees the same slips: the runs are paired episode by episode
// (`ropras3 report --against`).
//
// A suite splits into N shards deterministically by episode: the (run, episode) pairs in the
// file's order are dealt round-robin, pair g to shard g mod N, so shards are balanced even when
// a run has fewer episodes than there are shards. Each shard writes its own results files
// under the same identities; `ropras3 report` over all of them is the whole suite's table.
//
// The file (all keys but "groups" optional):
//   { "description": "…", "seed": 2026, "episodes": 30,
//     "groups": [ { "worlds": ["lightdark"], "planners": ["rop", "pomcp"],
//                   "heuristics": ["default"], "budgets": [0.1, {"sims": 20}],
//                   "epsilons": [0], "episodes": 2, "max_plans": 10, "particles": 1000,
//                   "set": {"progressive_widening": 0} } ] }
// A budget is CPU seconds per planning call (a number) or {"sims": N}. Errors name the file
// and the field (groups[1].planners[0]: …).
#pragma once

#include <string>
#include <vector>

#include "sim/experiment/batch.h"

namespace ropras3::sim::experiment {

struct SuiteRun {
  BatchSettings batch;  // world resolved, out = the run's results file
  std::string label;    // "lightdark rop entropy 0.1 s"
};

struct Suite {
  std::string name, file, description;
  std::vector<SuiteRun> runs;
  int episodes() const;  // over all runs
};

// One shard of a suite: index in [0, count).
struct Shard {
  int index = 0, count = 1;
};
// "I/N" with 0 <= I < N; throws std::invalid_argument naming --shard.
Shard parse_shard(const std::string& text);

// The committed suites (bench/suites/*.json without the extension), sorted.
std::vector<std::string> committed_suite_names();
// `name` itself when it is a file, else bench/suites/NAME.json; throws std::invalid_argument
// listing the committed suites when it is neither.
std::string resolve_suite_file(const std::string& name);

// Reads and checks a suite file and expands it into runs whose results files go under
// `out_dir` (one file per run; a shard's files carry ".shard-I-of-N" before ".jsonl").
// Throws std::invalid_argument naming the file and the field.
Suite load_suite(const std::string& name_or_file, const std::string& out_dir,
                 const Shard& shard = {});

// The episodes of each run (in suite order) that belong to `shard`.
std::vector<std::vector<int>> shard_episodes(const Suite& suite, const Shard& shard);

}  // namespace ropras3::sim::experiment
