// The results table (`ropras3 report`, and the table `run` and `bench` print at the end): one
// row per run setting, with what a researcher needs to judge the row.
//
// Rows are never merged silently: a row is every record whose settings agree on everything that
// changes results (RowKey: the world file's contents, the --set entries, planner, heuristic as
// resolved, ε, budget, --max-plans, particles and base seed). Runs that differ in any of them
// are separate rows, and the setting that tells them apart is in the row (a world whose name two
// different files share is told by its hash).
//
// Per row: episodes; success % with its Wilson 95 % interval; the outcome of every episode
// (goal / captured / danger / timeout / unfinished, as the records name them); mean total and
// discounted reward and mean steps, each with its standard error; planning calls per episode
// (the paper's "# episodes"); CPU seconds and simulations per planning call; the reference
// policy's (SBMP's) failure rate.
#pragma once

#include <compare>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ropras3::sim::experiment {

// The settings that make a row, each as the record stores it (JSON text; "" when the record
// lacks it, as records written before the setting was recorded do).
struct RowKey {
  std::string name;   // world_text: first, so that rows are in the order of their worlds' names
  std::string world;  // the world's hash when the record has one, else its path
  std::string set, planner, heuristic, epsilon, budget, max_plans, particles, seed;
  auto operator<=>(const RowKey&) const = default;
};
RowKey row_key(const nlohmann::json& record);

// For a user: "100 sims", "0.1 s".
std::string budget_text(const nlohmann::json& budget);
// The heuristic as resolved ("default" in an older record: the one it used), with " ε=0.1" when
// ε-exploration was on.
std::string heuristic_text(const nlohmann::json& record);
// The world's file name without folder or extension, with its --set entries ("maze2d
// tree_depth=4").
std::string world_text(const nlohmann::json& record);

enum class ReportFormat { Markdown, Csv };
std::string format_report(const std::vector<nlohmann::json>& records, ReportFormat format);

}  // namespace ropras3::sim::experiment
