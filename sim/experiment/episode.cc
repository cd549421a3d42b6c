#include "sim/experiment/episode.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "sim/scenarios/scenario.h"

namespace ropras3::sim::experiment {
namespace pomdp = planner::pomdp;
namespace solvers = planner::solvers;
namespace agent = planner::agent;
using nlohmann::json;

// No wall-clock cap on RRT-Connect: an iteration cap bounds every call instead, since a
// search that ends by the clock would make the same seed and simulation budget plan
// differently on a busy machine. 4000 iterations (about 1 ms) keeps a failing query, e.g.
// towards a target the danger keep-out has cut off, from eating the budget. A world tunes its
// reference planner in <custom>: `rrt_max_iterations`, `rrt_range` (longest tree edge, m) and
// `rrt_extend` (1: a blocked extension keeps its free part). The maze sets all three;
// `ropras3 world reference worlds/maze2d.xml` measures its failure rate with and without them.
planner::motion::RrtSettings reference_rrt_settings(const planner::Scene& scene) {
  planner::motion::RrtSettings s;
  s.max_seconds = 0;
  const planner::TaskParams& p = scene.params;
  s.max_iterations = int(p.extra_or("rrt_max_iterations", 4000, 1, 1e7, true));
  s.range = p.extra_or("rrt_range", s.range, 0, std::numeric_limits<double>::infinity());
  s.extend_to_collision = p.extra_or("rrt_extend", 0, 0, 1, true) != 0;
  return s;
}

// A world entry out of range surfaces as std::invalid_argument naming the entry; callers see
// the world file's name in front of it.
template <class F>
auto naming_world(const world::World& world, F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(world.path() + ": " + e.what());
  }
}

planner::motion::RrtSettings reference_rrt_settings(const world::World& world) {
  return naming_world(world, [&] { return reference_rrt_settings(world.scene()); });
}

WorldPlanning::WorldPlanning(const world::World& world)
    : wiring_(agent::wire_motion(world.scene(), reference_rrt_settings(world))) {}

std::uint64_t episode_seed(std::uint64_t seed, int k) {
  planner::Rng mix(seed * 0x9e3779b97f4a7c15ULL + std::uint64_t(k) + 1);
  return mix();
}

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

// The true state as positions: robots, then the target (Drone Tag).
json true_positions(const pomdp::Model& model, const pomdp::State& s) {
  json out = json::object();
  const int dims = model.robot_dims();
  json robots = json::array();
  for (int r = 0; r < model.robots(); ++r) robots.push_back(vec(model.robot_position(s, r), dims));
  out["robots"] = robots;
  if (model.tracks_target()) out["target"] = vec(model.uncertain_position(s), 3);
  return out;
}

json belief_record(const pomdp::Model& model, const pomdp::ParticleBelief& b, int keep,
                   planner::Rng& rng) {
  const pomdp::BeliefSummary sum = b.summary(model);
  json out;
  out["mean"] = vec(sum.mean, 3);
  out["spread"] = vec(sum.spread, 3);
  out["entropy"] = std::round(sum.entropy * 1e4) / 1e4;
  out["ess"] = std::round(sum.ess * 10) / 10;
  // An even sample of particles drawn by weight (what the video shows as the belief).
  json particles = json::array();
  for (int i = 0; i < keep && b.size() > 0; ++i)
    particles.push_back(vec(model.uncertain_position(b.sample(rng)), 3));
  out["particles"] = particles;
  return out;
}

json plan_record(const solvers::Plan& plan) {
  const solvers::PlanStats& s = plan.stats;
  return {{"macro", moves_text(plan.action.moves)},
          {"robots", plan.action.robots},
          {"simulations", s.simulations},
          {"tree_nodes", s.tree_nodes},
          {"depth", s.depth_reached},
          {"root_actions", s.root_actions},
          {"sbmp_calls", s.sbmp_calls},
          {"sbmp_failures", s.sbmp_failures},
          {"sbmp_seconds", s.sbmp_seconds},
          {"seconds", s.total_seconds},
          {"value", s.root_value}};
}

}  // namespace

static json episode_body(const world::World& world, const WorldPlanning& planning,
                         const EpisodeSettings& settings, std::uint64_t seed,
                         const EpisodeHooks& hooks) {
  const auto wall_start = std::chrono::steady_clock::now();
  // Independent streams: the world's randomness (layout, start, slips, readings), the
  // agent's (belief updates, recording) and the planner's seeds never share draws, so
  // changing the planner does not change the world an episode faces.
  planner::Rng root(seed);
  planner::Rng world_rng = root.split(), agent_rng = root.split(), plan_seeds = root.split();

  const scenarios::Scenario& scenario = scenarios::of(world);
  physics::Environment env(world, scenario, settings.settle);
  const planner::Scene scene = env.draw_scene(world_rng);
  agent::KitOptions kit_options;
  kit_options.heuristic = settings.heuristic;
  kit_options.targets.epsilon = settings.epsilon;
  const agent::PlannerKit kit(scene, planning.free(), planning.sbmp(), kit_options);
  const pomdp::Model& model = kit.model();
  auto solver = kit.make_solver(settings.planner);

  env.reset(model, world_rng);
  if (hooks.on_start) hooks.on_start(env.model(), env.data(), scene);
  pomdp::ParticleBelief belief = kit.initial_belief(settings.particles, agent_rng);

  json record;
  record["episode_seed"] = seed;
  record["scenario"] = scene.params.scenario;
  record["heuristic_used"] = kit.heuristic();
  if (json layout = scenario.layout(scene); !layout.is_null()) record["layout"] = layout;
  record["start"] = true_positions(model, env.state());
  json trajectory = json::array();

  const double gamma = model.discount();
  double total = 0, discounted = 0, discount = 1;
  long sbmp_calls = 0, sbmp_failures = 0;
  int plans = 0, steps = 0;
  double plan_seconds = 0;
  bool terminal = false;
  double last_reward = 0;
  const int n = model.robots();
  const int max_steps = settings.max_steps > 0
                            ? std::min(settings.max_steps, scene.params.max_steps)
                            : scene.params.max_steps;

  const int max_plans = settings.max_plans >= 0
                            ? settings.max_plans
                            : int(scene.params.extra_or("max_plans", 0, 0, 1e9, true));
  record["max_plans"] = max_plans;
  record["max_steps"] = max_steps;

  while (!terminal && steps < max_steps) {
    if (max_plans > 0 && plans >= max_plans) break;
    const solvers::Plan plan = solver->plan(belief, settings.budget, plan_seeds());
    ++plans;
    sbmp_calls += plan.stats.sbmp_calls;
    sbmp_failures += plan.stats.sbmp_failures;
    plan_seconds += plan.stats.total_seconds;
    if (plan.action.steps() == 0)
      throw std::logic_error(solver->name() + " returned an empty macro action");
    json plan_json = plan_record(plan);
    for (int k = 0; k < plan.action.steps() && !terminal && steps < max_steps; ++k) {
      const std::span<const planner::Move> joint(&plan.action.moves[std::size_t(k) * n],
                                                 std::size_t(n));
      json step;
      step["t"] = steps;
      if (k == 0) step["plan"] = plan_json;
      step["action"] = moves_text(joint);
      step["belief"] = belief_record(model, belief, settings.recorded_particles, agent_rng);
      physics::SubstepCallback substep;
      if (hooks.on_substep)
        substep = [&](const mjData& d) {
          hooks.on_substep(env.model(), const_cast<mjData*>(&d), step);
        };
      const physics::TrueStep truth = env.step(joint, world_rng, substep);
      belief.update(model, joint, truth.obs, agent_rng);

      total += truth.reward;
      discounted += discount * truth.reward;
      discount *= gamma;
      last_reward = truth.reward;
      terminal = truth.terminal;
      ++steps;

      step["actual"] = moves_text(truth.actual);
      json blocked = json::array();
      for (bool b : truth.blocked) blocked.push_back(b);
      step["blocked"] = blocked;
      step["true"] = true_positions(model, truth.state);
      step["reward"] = truth.reward;
      step["sim_time"] = env.data()->time;
      json obs = {{"reading", truth.obs.reading}, {"terminal", truth.obs.terminal}};
      if (truth.obs.reading) {
        json v = json::array();
        for (int i = 0; i < truth.obs.n; ++i) v.push_back(std::round(truth.obs.v[i] * 1e4) / 1e4);
        obs["v"] = v;
      }
      step["obs"] = obs;
      if (hooks.on_step) hooks.on_step(env.model(), const_cast<mjData*>(env.data()), step);
      trajectory.push_back(std::move(step));
      if (settings.replan_on_reading && truth.obs.reading) break;
    }
  }
  const scenarios::Outcome outcome = terminal ? scenario.outcome(model, env.state(), last_reward)
                                              : scenarios::Outcome{"unfinished", false};
  if (hooks.on_end) hooks.on_end(env.model(), env.physics().mutable_data(), outcome.name);
  record["outcome"] = outcome.name;
  record["success"] = outcome.success;
  record["total_reward"] = total;
  record["discounted_reward"] = discounted;
  record["steps"] = steps;
  record["plans"] = plans;
  record["sbmp_calls"] = sbmp_calls;
  record["sbmp_failures"] = sbmp_failures;
  record["plan_seconds"] = plan_seconds;
  record["sim_seconds"] = env.data()->time;
  record["wall_seconds"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  record["trajectory"] = std::move(trajectory);
  return record;
}

json run_episode(const world::World& world, const WorldPlanning& planning,
                 const EpisodeSettings& settings, std::uint64_t seed, const EpisodeHooks& hooks) {
  return naming_world(world, [&] { return episode_body(world, planning, settings, seed, hooks); });
}

}  // namespace ropras3::sim::experiment
