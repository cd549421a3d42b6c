// An episode's record as typed data: what the episode loop fills step by step, what the
// recording hooks turn into overlays, and what the results file stores. JSON exists only at
// the file's edge (to_json), where positions are rounded to 0.1 mm.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "planner/moves.h"
#include "planner/pomdp/state.h"
#include "planner/solvers/solver.h"

namespace ropras3::sim::experiment {

// Where the bodies of a state are: the robots, then the target (Drone Tag).
struct Positions {
  int dims = 2;  // coordinates per robot the file keeps (2 for a planar robot)
  std::vector<Eigen::Vector3d> robots;
  std::optional<Eigen::Vector3d> target;
};

// The belief the agent acted on: its summary and a sample of particles drawn by weight.
struct BeliefRecord {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d spread = Eigen::Vector3d::Zero();
  double entropy = 0;
  double ess = 0;
  std::vector<Eigen::Vector3d> particles;  // uncertain positions (see of_target)
  // Their weights relative to the heaviest (1) when the whole belief was recorded; empty when
  // `particles` is a sample drawn by weight (each then stands for an equal share).
  std::vector<double> weights;
  bool of_target = false;  // positions of the target the robots chase, not of robot 0
};

// One planning call: the macro action and the solver's statistics.
struct PlanRecord {
  planner::MacroAction action;
  planner::solvers::PlanStats stats;
};

// One primitive step. The first four fields are set before the step (the recording hooks see
// them during its physics sub-steps); the rest once it is done.
struct StepRecord {
  int t = 0;
  std::optional<PlanRecord> plan;     // the plan made at this step, if one was
  std::vector<planner::Move> action;  // the joint move commanded (one per robot)
  BeliefRecord belief;                // before the step's update
  std::vector<planner::Move> actual;  // after slip
  std::vector<bool> blocked;          // per robot: contacts or the map's edge stopped it
  Positions truth;                    // the true state reached
  double reward = 0;
  double sim_time = 0;  // MuJoCo's clock at the end of the step
  planner::pomdp::Observation obs;
};

struct EpisodeRecord {
  std::uint64_t episode_seed = 0;
  std::string scenario;
  std::string heuristic_used;
  nlohmann::json layout;  // the scenario's record of the episode's drawn layout, or null
  Positions start;
  int max_plans = 0;
  int max_steps = 0;
  bool replan_on_reading = true;  // the rule the episode ran under (episode.h)
  double replan_risk = 0;         // the world's replan_risk the episode ran under (episode.h)
  int risk_replans = 0;           // macro actions cut short by it
  std::string outcome;
  bool success = false;
  double total_reward = 0;
  double discounted_reward = 0;
  int steps = 0;
  int plans = 0;
  long sbmp_calls = 0;
  long sbmp_failures = 0;
  double plan_seconds = 0;
  double sim_seconds = 0;
  double wall_seconds = 0;
  std::vector<StepRecord> trajectory;
};

// The results file's form (field names: README, "Running experiments").
nlohmann::json to_json(const StepRecord& step);
nlohmann::json to_json(const EpisodeRecord& episode);

}  // namespace ropras3::sim::experiment
