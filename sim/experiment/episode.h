// sim::experiment::run_episode: one closed-loop run of an agent in a MuJoCo world.
//
//   initial belief → plan a macro action with the budget → execute it primitive by primitive
//   in MuJoCo, updating the belief after every observation → replan → … until termination.
//
// Replanning rule: the agent replans when its macro action is used up, and (unless the world's
// `replan_on_reading` is 0) early when a step brought a sensor reading (a landmark or light
// reading): a reading changes the belief by more than the plan assumed, so the rest of the
// macro action was chosen for a belief the agent no longer holds. Drone Tag sets it to 0: its
// run is 40 planning calls of macro actions, and with the target in range every step brings a
// reading, so replanning on readings would spend the calls one step at a time.
// With the world's `replan_risk` ρ > 0 (a <custom> entry or `--set replan_risk=ρ`; default 0,
// off) the agent also replans before any move after a macro action's first when its belief
// gives the rest of the macro action (`replan_risk_steps` moves of it, when > 0) a probability
// above ρ of ending in a loss (a danger zone; pomdp::loss_probability): the macro action was
// chosen for an older belief. Measured in planner/README.md: it seldom fires, because the
// danger zones the maze's agent enters are ones its belief does not see coming.
//
// Everything is recorded per step (true state, commanded and actual moves, observation,
// reward, belief summary with a sample of particles, planner statistics), so an episode can be
// judged, tabulated and rendered later without re-planning.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "planner/solvers/solver.h"
#include "sim/experiment/record.h"
#include "sim/experiment/world_planning.h"
#include "sim/physics/environment.h"
#include "sim/world/world.h"

namespace ropras3::sim::experiment {

struct EpisodeSettings {
  std::string planner = "rop";
  std::string heuristic;  // empty: the scenario's default
  double epsilon = 0;     // epsilon-exploration of the sampling heuristic
  // Per planning call. Unset (neither seconds nor simulations): the world's planning time,
  // its <custom> plan_seconds, else its scenario's (Light-Dark 0.1 s, others 1 s).
  planner::solvers::Budget budget;
  std::size_t particles = 1000;
  // Particles kept per step in the record (for rendering): all of them with their weights when
  // the belief has no more, else a sample of this many drawn by weight. They come from the
  // record's own random stream, so the count changes nothing else about the episode.
  int recorded_particles = 32;
  int max_plans = -1;  // > 0: stop after this many planning calls; 0: never; < 0: the world's
                       // <custom> max_plans if it has one (Drone Tag: 40), else never
  int max_steps = 0;   // > 0: stop after this many primitive steps (else the world's)
  int replan_on_reading = -1;  // 1 or 0; < 0: the world's <custom> replan_on_reading, else 1
  physics::SettleSettings settle;
};

// Hooks for a live viewer or recorder (all optional).
struct EpisodeHooks {
  // Once the episode's world is set up and the robots placed, before the first plan, with the
  // true positions the episode starts from.
  std::function<void(const mjModel*, const mjData*, const planner::Scene&, const Positions&)>
      on_start;
  // After the last step, with the outcome ("goal", "danger", "captured", "timeout", …).
  std::function<void(const mjModel*, mjData*, const std::string& outcome)> on_end;
  // After every physics sub-step, with the step's record so far (see StepRecord).
  std::function<void(const mjModel*, mjData*, const StepRecord& step)> on_substep;
  // After every primitive step, with its record.
  std::function<void(const mjModel*, mjData*, const StepRecord& step)> on_step;
};

// Runs one episode and returns its record (record.h; to_json gives the results file's form).
// `seed` decides everything: the episode's layout, the true start, the slips, the noise and
// the planner's seeds. Errors from a world entry out of range name the world file.
EpisodeRecord run_episode(const world::World& world, const WorldPlanning& planning,
                          const EpisodeSettings& settings, std::uint64_t seed,
                          const EpisodeHooks& hooks = {});

// The seed of episode k of a run with base seed `seed` (well mixed, so episodes differ).
std::uint64_t episode_seed(std::uint64_t seed, int k);

}  // namespace ropras3::sim::experiment
