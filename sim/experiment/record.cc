#include "sim/experiment/record.h"

#include <cmath>
#include <span>

namespace ropras3::sim::experiment {
using nlohmann::json;

namespace {

json vec(const Eigen::Vector3d& p, int dims) {
  json a = json::array();
  for (int i = 0; i < dims; ++i) a.push_back(std::round(p[i] * 1e4) / 1e4);
  return a;
}

std::string moves_text(std::span<const planner::Move> moves) {
  std::string s;
  for (planner::Move m : moves) s += planner::move_name(m);
  return s;
}

json positions(const Positions& p) {
  json out = json::object();
  json robots = json::array();
  for (const Eigen::Vector3d& r : p.robots) robots.push_back(vec(r, p.dims));
  out["robots"] = robots;
  if (p.target) out["target"] = vec(*p.target, 3);
  return out;
}

json belief(const BeliefRecord& b) {
  json out;
  out["mean"] = vec(b.mean, 3);
  out["spread"] = vec(b.spread, 3);
  out["entropy"] = std::round(b.entropy * 1e4) / 1e4;
  out["ess"] = std::round(b.ess * 10) / 10;
  json particles = json::array();
  for (const Eigen::Vector3d& p : b.particles) particles.push_back(vec(p, 3));
  out["particles"] = particles;
  if (!b.weights.empty()) {
    json w = json::array();
    for (double x : b.weights) w.push_back(std::round(x * 1e4) / 1e4);
    out["weights"] = w;
  }
  return out;
}

json plan(const PlanRecord& plan) {
  const planner::solvers::PlanStats& s = plan.stats;
  json out = {{"macro", moves_text(plan.action.moves)},
              {"robots", plan.action.robots},
              {"simulations", s.simulations},
              {"tree_nodes", s.tree_nodes},
              {"depth", s.depth_reached},
              {"root_actions", s.root_actions},
              {"sbmp_calls", s.sbmp_calls},
              {"sbmp_failures", s.sbmp_failures},
              {"sbmp_seconds", s.sbmp_seconds},
              {"seconds", s.total_seconds},
              {"wall_seconds", s.wall_seconds},
              {"value", s.root_value}};
  if (s.capped) out["capped"] = true;  // only then: records of uncapped calls are unchanged
  return out;
}

}  // namespace

json to_json(const StepRecord& r) {
  json step;
  step["t"] = r.t;
  if (r.plan) step["plan"] = plan(*r.plan);
  step["action"] = moves_text(r.action);
  step["belief"] = belief(r.belief);
  step["actual"] = moves_text(r.actual);
  json blocked = json::array();
  for (bool b : r.blocked) blocked.push_back(b);
  step["blocked"] = blocked;
  step["true"] = positions(r.truth);
  step["reward"] = r.reward;
  step["sim_time"] = r.sim_time;
  json obs = {{"reading", r.obs.reading}, {"terminal", r.obs.terminal}};
  if (r.obs.reading) {
    json v = json::array();
    for (int i = 0; i < r.obs.n; ++i) v.push_back(std::round(r.obs.v[i] * 1e4) / 1e4);
    obs["v"] = v;
  }
  step["obs"] = obs;
  return step;
}

json to_json(const EpisodeRecord& e) {
  json record;
  record["episode_seed"] = e.episode_seed;
  record["scenario"] = e.scenario;
  record["heuristic_used"] = e.heuristic_used;
  if (!e.layout.is_null()) record["layout"] = e.layout;
  record["start"] = positions(e.start);
  record["max_plans"] = e.max_plans;
  record["max_steps"] = e.max_steps;
  record["replan_on_reading"] = e.replan_on_reading;
  record["replan_risk"] = e.replan_risk;
  record["risk_replans"] = e.risk_replans;
  record["outcome"] = e.outcome;
  record["success"] = e.success;
  record["total_reward"] = e.total_reward;
  record["discounted_reward"] = e.discounted_reward;
  record["steps"] = e.steps;
  record["plans"] = e.plans;
  record["sbmp_calls"] = e.sbmp_calls;
  record["sbmp_failures"] = e.sbmp_failures;
  record["plan_seconds"] = e.plan_seconds;
  record["sim_seconds"] = e.sim_seconds;
  record["wall_seconds"] = e.wall_seconds;
  json trajectory = json::array();
  for (const StepRecord& s : e.trajectory) trajectory.push_back(to_json(s));
  record["trajectory"] = std::move(trajectory);
  return record;
}

}  // namespace ropras3::sim::experiment
