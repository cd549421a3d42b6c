// The paired report: a reference planner against each baseline run on the same episodes.
//
// Runs with the same world (file and --set entries), budget, --max-plans, particles and base
// seed (every setting of their report rows but planner and heuristic) are paired episode by
// episode: episode k of both started from the same state and drew the same slips, so the
// difference between them is the planners' alone. Per pair of runs: each success rate with its
// Wilson interval, the paired difference in success (reference − baseline, Newcombe's interval)
// with the exact McNemar p-value, and the paired difference in total reward (t interval).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/experiment/report.h"

namespace ropras3::sim::experiment {

// Sorts records into one order that does not depend on the order they were read or run in
// (run identity, then episode), so sharded and unsharded runs report the same bytes.
void sort_records(std::vector<nlohmann::json>& records);

// `against`: "PLANNER" or "PLANNER:HEURISTIC" (e.g. "rop", "rop:entropy"): the reference rows.
// Every other planner's row at the same world, budget and seed is a baseline. Throws
// std::invalid_argument naming --against when no record has that planner (and heuristic).
std::string format_paired_report(const std::vector<nlohmann::json>& records,
                                 const std::string& against, ReportFormat format);

}  // namespace ropras3::sim::experiment
