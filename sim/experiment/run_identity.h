// A run's identity: every setting that changes an episode's results, carried by each record of
// a results file, so that resuming (ResultsFile) and reporting never mix two runs.
//
// The fields: world (its path), world_hash (the compiled world: the file, the models it
// includes and their meshes), planner, heuristic (as resolved: the scenario's default named),
// budget ({"seconds": s} or {"sims": n}), seed, particles, epsilon, max_plans (as resolved:
// the world's cap named) and set (the --set overrides, when there are any).
#pragma once

#include <mujoco/mujoco.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ropras3::sim::experiment {

// The identity fields, in the order mismatches are reported.
const std::vector<std::string>& identity_fields();

// "fnv1a64:<16 hex digits>" of the compiled model (MuJoCo's binary form of it): the same world
// file, includes and meshes give the same text; any edit that changes the model changes it.
std::string model_hash(const mjModel* model);

// Empty when `record` belongs to the run `identity`; else the first setting that differs,
// said for a user with the flag that sets it ("particles (--particles) is 500 there but 1000
// now"). A field the record lacks but the identity has (a file written before ropras3 recorded
// it) is a mismatch too: that file's setting cannot be checked.
std::string identity_mismatch(const nlohmann::json& record, const nlohmann::json& identity);

// One line naming a record's run for messages: "maze2d rop entropy 100 sims seed 1 …".
std::string identity_text(const nlohmann::json& record);

}  // namespace ropras3::sim::experiment

namespace ropras3::sim::experiment {

// The records of one results file, for merging several into one report.
struct ResultsOf {
  std::string file;
  std::vector<nlohmann::json> records;
};

// Every record of `files` with each episode of each run once: a repeat (two runs that shared
// an --out before it was locked, or one file named twice) is dropped, the first kept. Each
// drop is said in `dropped`, one line per (file, run, file holding the first): "FILE: episodes
// 0, 1 of run (…) already in FIRST; dropped".
std::vector<nlohmann::json> unique_episodes(const std::vector<ResultsOf>& files,
                                            std::vector<std::string>& dropped);

}  // namespace ropras3::sim::experiment
