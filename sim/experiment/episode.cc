#include "sim/experiment/episode.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "planner/agent/kit.h"
#include "planner/pomdp/belief.h"
#include "sim/scenarios/scenario.h"

namespace ropras3::sim::experiment {
namespace pomdp = planner::pomdp;
namespace solvers = planner::solvers;
namespace agent = planner::agent;

std::uint64_t episode_seed(std::uint64_t seed, int k) {
  planner::Rng mix(seed * 0x9e3779b97f4a7c15ULL + std::uint64_t(k) + 1);
  return mix();
}

namespace {

// The true state as positions: robots, then the target (Drone Tag).
Positions true_positions(const pomdp::Model& model, const pomdp::State& s) {
  Positions out;
  out.dims = model.robot_dims();
  for (int r = 0; r < model.robots(); ++r) out.robots.push_back(model.robot_position(s, r));
  if (model.tracks_target()) out.target = model.uncertain_position(s);
  return out;
}

BeliefRecord belief_record(const pomdp::Model& model, const pomdp::ParticleBelief& b, int keep,
                           planner::Rng& rng) {
  const pomdp::BeliefSummary sum = b.summary(model);
  BeliefRecord out;
  out.mean = sum.mean;
  out.spread = sum.spread;
  out.entropy = sum.entropy;
  out.ess = sum.ess;
  out.of_target = model.tracks_target();
  // The whole belief with its weights when it fits (the video colours them by weight), else a
  // sample drawn by weight (each an equal share).
  if (keep > 0 && b.size() <= std::size_t(keep)) {
    double max_w = 0;
    for (double w : b.weights()) max_w = std::max(max_w, w);
    for (std::size_t i = 0; i < b.size(); ++i) {
      out.particles.push_back(model.uncertain_position(b.particle(i)));
      out.weights.push_back(max_w > 0 ? b.weight(i) / max_w : 1.0);
    }
    return out;
  }
  for (int i = 0; i < keep && b.size() > 0; ++i)
    out.particles.push_back(model.uncertain_position(b.sample(rng)));
  return out;
}

}  // namespace

static EpisodeRecord episode_body(const world::World& world, const WorldPlanning& planning,
                                  const EpisodeSettings& settings, std::uint64_t seed,
                                  const EpisodeHooks& hooks) {
  const auto wall_start = std::chrono::steady_clock::now();
  // Independent streams: the world's randomness (layout, start, slips, readings), the
  // agent's (belief updates), the planner's seeds and the record's sample of particles never
  // share draws, so changing the planner does not change the world an episode faces, and
  // recording more or fewer particles changes nothing else.
  planner::Rng root(seed);
  planner::Rng world_rng = root.split(), agent_rng = root.split(), plan_seeds = root.split();
  planner::Rng record_rng = root.split();
  planner::Rng risk_rng = root.split();  // after the others: adding it moved none of their draws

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
  EpisodeRecord record;
  record.start = true_positions(model, env.state());
  if (hooks.on_start) hooks.on_start(env.model(), env.data(), scene, record.start);
  pomdp::ParticleBelief belief = kit.initial_belief(settings.particles, agent_rng);

  record.episode_seed = seed;
  record.scenario = scene.params.scenario;
  record.heuristic_used = kit.heuristic();
  record.layout = scenario.layout(scene);

  const double gamma = model.discount();
  double discount = 1;
  bool terminal = false;
  double last_reward = 0;
  const int n = model.robots();
  record.max_steps = settings.max_steps > 0 ? std::min(settings.max_steps, scene.params.max_steps)
                                            : scene.params.max_steps;
  record.max_plans = settings.max_plans >= 0
                         ? settings.max_plans
                         : int(scene.params.extra_or("max_plans", 0, 0, 1e9, true));
  record.replan_on_reading = settings.replan_on_reading >= 0
                                 ? settings.replan_on_reading != 0
                                 : scene.params.extra_or("replan_on_reading", 1, 0, 1, true) != 0;
  record.replan_risk = scene.params.extra_or("replan_risk", 0, 0, 1, false);
  // How many of the macro action's remaining moves the risk check looks at: 1 the next move
  // alone, 0 all of them.
  const int risk_steps = int(scene.params.extra_or("replan_risk_steps", 0, 0, 1e6, true));

  const solvers::Budget budget = settings.budget.seconds > 0 || settings.budget.simulations > 0
                                     ? settings.budget
                                     : solvers::Budget::time(scenarios::plan_seconds(world));

  while (!terminal && record.steps < record.max_steps) {
    if (record.max_plans > 0 && record.plans >= record.max_plans) break;
    const solvers::Plan plan = solver->plan(belief, budget, plan_seeds());
    ++record.plans;
    record.sbmp_calls += plan.stats.sbmp_calls;
    record.sbmp_failures += plan.stats.sbmp_failures;
    record.plan_seconds += plan.stats.total_seconds;
    if (plan.action.steps() == 0)
      throw std::logic_error(solver->name() + " returned an empty macro action");
    for (int k = 0; k < plan.action.steps() && !terminal && record.steps < record.max_steps; ++k) {
      const int left = plan.action.steps() - k;
      const int risk_lookahead = risk_steps > 0 ? std::min(risk_steps, left) : left;
      const std::span<const planner::Move> joint(&plan.action.moves[std::size_t(k) * n],
                                                 std::size_t(n));
      if (k > 0 && record.replan_risk > 0 &&
          pomdp::loss_probability(model, belief,
                                  std::span<const planner::Move>(plan.action.moves)
                                      .subspan(std::size_t(k) * n, std::size_t(risk_lookahead) * n),
                                  risk_rng) > record.replan_risk) {
        ++record.risk_replans;
        break;
      }
      StepRecord step;
      step.t = record.steps;
      if (k == 0) step.plan = PlanRecord{plan.action, plan.stats};
      step.action.assign(joint.begin(), joint.end());
      step.belief = belief_record(model, belief, settings.recorded_particles, record_rng);
      physics::SubstepCallback substep;
      if (hooks.on_substep)
        substep = [&](const mjData& d) {
          hooks.on_substep(env.model(), const_cast<mjData*>(&d), step);
        };
      const physics::TrueStep truth = env.step(joint, world_rng, substep);
      belief.update(model, joint, truth.obs, agent_rng);

      record.total_reward += truth.reward;
      record.discounted_reward += discount * truth.reward;
      discount *= gamma;
      last_reward = truth.reward;
      terminal = truth.terminal;
      ++record.steps;

      step.actual = truth.actual;
      step.blocked = truth.blocked;
      step.truth = true_positions(model, truth.state);
      step.reward = truth.reward;
      step.sim_time = env.data()->time;
      step.obs = truth.obs;
      if (hooks.on_step) hooks.on_step(env.model(), const_cast<mjData*>(env.data()), step);
      record.trajectory.push_back(std::move(step));
      if (record.replan_on_reading && truth.obs.reading) break;
    }
  }
  const scenarios::Outcome outcome = terminal ? scenario.outcome(model, env.state(), last_reward)
                                              : scenarios::Outcome{"unfinished", false};
  if (hooks.on_end) hooks.on_end(env.model(), env.physics().mutable_data(), outcome.name);
  record.outcome = outcome.name;
  record.success = outcome.success;
  record.sim_seconds = env.data()->time;
  record.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return record;
}

EpisodeRecord run_episode(const world::World& world, const WorldPlanning& planning,
                          const EpisodeSettings& settings, std::uint64_t seed,
                          const EpisodeHooks& hooks) {
  return world::naming_file(world,
                            [&] { return episode_body(world, planning, settings, seed, hooks); });
}

}  // namespace ropras3::sim::experiment
