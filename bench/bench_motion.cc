// bench_motion: the motion core against OMPL, on the committed worlds and synthetic scenes
// (bench_motion_problems.h), in three honest pairings run query by query, interleaved:
//   ours        MotionPlanner (RRT-Connect alone, balanced trees: no lattice fallback, 2 s cap),
//               its path fashioned into a 10-step macro action as the POMDP asks
//   ours-path   the same plans, the path alone (a macro action of no steps): what OMPL's plans
//               make, so the pairing of planner against planner (the macro is ours' work only)
//   ompl+simd   OMPL 1.5 RRTConnect with our SimdChecker as its state and motion validator
//   ompl+fcl    OMPL 1.5 RRTConnect with FCL 0.7 and OMPL's discrete motion validator
// plus "reference", our planner as the reference policy runs it (4000 iterations, then the move
// lattice's path), and on request (--pairings) "ours+alternate", ours growing the two trees in
// turn as OMPL's does (RrtSettings::balance off; ours grows the smaller tree). All use the same
// configuration box, range (derived from the scene) and collision resolution, and the same 2 s cap;
// every run's generators are seeded with the run's seed before the clock starts (OMPL's too:
// SeededSampler). Times are the planning thread's CPU time. Each query and seed runs twice per
// pairing, in two passes over the queries: first without a clock reading inside the plan (the
// totals), then with its phases timed (search, simplification, macro: the phase columns), so no
// pairing's total carries the phase readings (ours takes eight steady-clock readings, OMPL three);
// the two runs do the same work (checked: the same path cost, else counted and reported at the
// end). Then the checkers alone: single states and planner-like motions, SIMD (tree broad phase),
// SIMD without the broad phase, and the scalar reference.
//
//   taskset -c 0 build/bin/bench_motion          # everything: the tables of bench/README.md
//                                                # (pinned: this VM's CPUs were seen to differ)
//   build/bin/bench_motion maze2d random3d_4     # only problems whose name contains these
//   build/bin/bench_motion --pairings ours       # only these pairings (for a profile)
//   build/bin/bench_motion --min-runs 20000      # more runs per problem (default 1000)
//   build/bin/bench_motion --worlds DIR          # the worlds of another folder
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "bench/bench_motion_ompl.h"
#include "bench/bench_motion_problems.h"
#include "planner/cpu_clock.h"
#include "planner/motion/scalar_checker.h"
#include "sim/world/world_files.h"

namespace bench {
namespace {

constexpr double kCap = 2.0;  // seconds per plan, every pairing
constexpr int kHard = 120;    // non-trivial queries kept per problem
constexpr int kEasy = 40;     // trivial (straight-line) queries kept per problem
// Runs per problem and kind (queries repeat with new seeds); --min-runs. A thousand: at 120 (one
// seed a query) OMPL's Random3D #4 median was 51-53 µs, at 1,080 41 µs (2026-12-25), its
// distribution wide enough (p95 about seven times the median) that one seed a query misjudged a
// ratio.
int g_min_runs = 1000;
constexpr int kSims = 150;       // simulations of the recording plans
constexpr int kMacroSteps = 10;  // the POMDP's macro-action length
constexpr int kChecks = 4000;    // states and motions per checker measurement
constexpr int kBatchReps = 50;   // passes over them in one batch measurement (short otherwise)

// The planning thread's CPU clock, the one the planner's budgets use: read twice per plan, at
// its ends. It is a system call, about 3 µs a reading on this VM (measured), so the phases
// inside a plan are timed with the steady clock (about 70 ns a reading) for every pairing: six
// CPU-clock readings inside a plan were most of a 20 µs plan.
double cpu_now() {
  return ropras3::planner::thread_cpu_seconds();
}
// What an empty interval of that clock measures (median of 2000): every plan's total includes
// it once, for every pairing alike; the tables' `less the clock` column compares the medians
// without it.
double clock_overhead() {
  std::vector<double> v;
  for (int i = 0; i < 2000; ++i) {
    const double a = cpu_now();
    v.push_back(cpu_now() - a);
  }
  std::nth_element(v.begin(), v.begin() + 1000, v.end());
  return v[1000];
}
double g_clock = 0;        // clock_overhead() at the start
int g_unmatched_runs = 0;  // runs whose untimed twin planned otherwise (reported at the end)
double wall_now() {
  return pm::now_seconds(pm::PhaseClock::Wall);
}

std::string loadavg() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

struct Run {
  bool solved = false;
  double total = 0, search = 0, simplify = 0, macro = 0;
  double iterations = 0, nodes = 0, raw_cost = 0, cost = 0;
  double states = 0;  // states checked by the search and the simplification
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(std::ceil(q * double(v.size())) - 1))];
}

struct Stats {
  std::vector<Run> runs;
  template <class F>
  double med(F f, bool solved_only = true) const {
    std::vector<double> v;
    for (const Run& r : runs)
      if (!solved_only || r.solved) v.push_back(f(r));
    return quantile(v, 0.5);
  }
  double total_q(double q) const {
    std::vector<double> v;
    for (const Run& r : runs) v.push_back(r.total);
    return quantile(v, q);
  }
  double solved() const {
    int n = 0;
    for (const Run& r : runs) n += r.solved;
    return runs.empty() ? 0 : 100.0 * n / double(runs.size());
  }
};

// A 95 % interval of the ratio of two pairings' median totals (other / ours), by the bootstrap:
// runs i of both are the same query with the same seed, so they are drawn in pairs, 1,000
// resamples with a fixed seed. "—" when the runs do not pair up.
std::string median_ratio_interval(const Stats& other, const Stats& ours) {
  const std::size_t n = ours.runs.size();
  if (n == 0 || other.runs.size() != n) return "—";
  constexpr int kResamples = 1000;
  planner::Rng rng(20261225);
  std::vector<double> ratios, a(n), b(n);
  ratios.reserve(kResamples);
  for (int r = 0; r < kResamples; ++r) {
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = rng.below(n);
      a[k] = other.runs[i].total;
      b[k] = ours.runs[i].total;
    }
    ratios.push_back(quantile(a, 0.5) / quantile(b, 0.5));
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.2f–%.2f×", quantile(ratios, 0.025), quantile(ratios, 0.975));
  return buf;
}

const std::vector<std::string> kPairings = {"ours",     "ours-path", "ompl+simd",
                                            "ompl+fcl", "reference", "ours+alternate"};

// The planners of one problem set, every pairing.
struct Planners {
  std::vector<std::unique_ptr<pm::MotionPlanner>> ours, reference, alt;
  std::vector<std::unique_ptr<pm::MotionPlanner::Workspace>> ours_ws, reference_ws, alt_ws;
  std::vector<std::unique_ptr<OmplSetup>> simd, fcl;

  Planners(const ProblemSet& set, const std::set<std::string>& pairings) {
    for (const planner::Scene& s : set.scenes) {
      pm::RrtSettings alone = set.settings;
      alone.lattice_fallback = false;
      alone.max_iterations = 10'000'000;
      alone.max_nodes = 200'000;
      alone.max_seconds = kCap;
      pm::RrtSettings ref = set.settings;
      auto make = [&](const pm::RrtSettings& rs) { return set.make(s, rs); };
      auto add = [&](std::vector<std::unique_ptr<pm::MotionPlanner>>& planners,
                     std::vector<std::unique_ptr<pm::MotionPlanner::Workspace>>& workspaces,
                     const pm::RrtSettings& rs) {
        planners.push_back(make(rs));
        workspaces.push_back(planners.back()->make_workspace());
      };
      add(ours, ours_ws, alone);
      add(reference, reference_ws, ref);
      if (pairings.count("ours+alternate")) {  // its planners (and move lattices) only when asked
        pm::RrtSettings in_turn = alone;
        in_turn.balance = false;
        add(alt, alt_ws, in_turn);
      }
      const int d = ours.back()->dims();
      if (pairings.count("ompl+simd"))
        simd.push_back(std::make_unique<OmplSetup>(s, d, set.settings, false));
      if (pairings.count("ompl+fcl"))
        fcl.push_back(std::make_unique<OmplSetup>(s, d, set.settings, true));
    }
  }
};

// `phases`: the phases timed (their clock readings inside the total), else the total alone.
// `steps`: the macro action's cap (0: the path alone).
Run run_ours(pm::MotionPlanner& p, pm::MotionPlanner::Workspace& ws, const Query& q,
             std::uint64_t seed, bool phases, int steps = kMacroSteps) {
  pm::PlanResult r;
  planner::Rng rng(seed);
  ws.clock = phases ? pm::PhaseClock::Wall : pm::PhaseClock::None;
  const double t0 = cpu_now();
  p.plan(q.start, q.goal, rng, steps, ws, r);
  Run out;
  out.total = cpu_now() - t0;
  out.solved = r.solved;
  out.search = r.search_seconds;
  out.simplify = r.simplify_seconds;
  out.macro = r.macro_seconds;
  out.iterations = r.iterations;
  out.nodes = r.tree_nodes;
  out.states = double(r.states_checked);
  out.raw_cost = r.raw_cost;
  out.cost = r.cost;
  return out;
}

Run run_ompl(OmplSetup& o, const Query& q, std::uint64_t seed, bool phases) {
  auto pdef = std::make_shared<ob::ProblemDefinition>(o.si);
  ob::ScopedState<> start(o.si->getStateSpace()), goal(o.si->getStateSpace());
  for (int k = 0; k < o.d; ++k) {
    start[k] = q.start[k];
    goal[k] = q.goal[k];
  }
  pdef->setStartAndGoalStates(start, goal);
  o.planner->clear();
  o.planner->seed(std::uint32_t(seed));  // both generators seeded before the clock
  SeededSimplifier simplifier(o.si, std::uint32_t(seed) + 1);
  o.planner->setProblemDefinition(pdef);
  Run out;
  *o.states = 0;
  const double t0 = cpu_now(), w0 = phases ? wall_now() : 0;
  const ob::PlannerStatus status = o.planner->solve(ob::timedPlannerTerminationCondition(kCap));
  const double w1 = phases ? wall_now() : 0;
  out.search = w1 - w0;
  out.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
  if (out.solved) {
    og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
    out.raw_cost = path.length();
    simplifier.reduceVertices(path, 32, 0, 1.0);
    out.simplify = phases ? wall_now() - w1 : 0;
    out.cost = path.length();
  }
  out.total = cpu_now() - t0;
  ob::PlannerData data(o.si);
  o.planner->getPlannerData(data);
  out.nodes = data.numVertices();
  out.states = double(*o.states);
  out.iterations = std::nan("");
  return out;
}

// One problem set's pairings, query by query, the pairings' order rotating.
std::map<std::string, std::array<Stats, 2>> run_pairings(const ProblemSet& set,
                                                         const std::set<std::string>& pairings) {
  Planners pl(set, pairings);
  std::map<std::string, std::array<Stats, 2>> out;  // [pairing][trivial]
  for (int kind = 0; kind < 2; ++kind) {
    std::vector<const Query*> qs;
    for (const Query& q : set.queries)
      if (q.trivial == bool(kind)) qs.push_back(&q);
    if (qs.empty()) continue;
    const int reps = (g_min_runs + int(qs.size()) - 1) / int(qs.size());
    // Each rep passes over the queries twice, the pairings' order rotating: untimed (the totals),
    // then with the phases timed (their columns), so a pairing's two runs of a query have every
    // other query between them. Twin runs back to back measured warm: caches, the allocator and
    // the branch predictors trained by the same query, which no plan in use enjoys (OMPL's
    // Drone Tag with pillars 8.4 µs cold, a second run 6.1 µs).
    // Each pairing plans a query of its own at every turn, a fixed share of the list apart
    // (pairing k plans query i + k n / pairings at turn i), so no run of a query follows
    // another pairing's run of it: ours' pairings repeat one search (ours-path is ours without
    // the macro; reference is ours until its iteration cap), and ours-path right after ours on
    // the same query and seed measured 10-20 % quicker than alone (2026-12-25).
    const std::size_t n = qs.size();
    for (int rep = 0; rep < reps; ++rep) {
      std::map<std::string, std::vector<Run>> bare;  // the untimed pass's runs, by query
      for (int pass = 0; pass < 2; ++pass) {
        const bool phases = pass == 1;
        std::map<std::string, std::vector<Run>> timed;  // this pass's runs, by query
        for (std::size_t i = 0; i < n; ++i) {
          const std::size_t turn = std::size_t(rep) * n + i;
          for (std::size_t j = 0; j < kPairings.size(); ++j) {
            const std::size_t k = (j + turn) % kPairings.size();
            const std::string& name = kPairings[k];
            if (!pairings.count(name)) continue;
            const std::size_t qi = (i + k * n / kPairings.size()) % n;
            const Query& q = *qs[qi];
            const std::uint64_t seed = 1000 + 7919 * std::uint64_t(rep) + qi;
            Run r;
            if (name == "ours")
              r = run_ours(*pl.ours[q.scene], *pl.ours_ws[q.scene], q, seed, phases);
            if (name == "ours-path")
              r = run_ours(*pl.ours[q.scene], *pl.ours_ws[q.scene], q, seed, phases, 0);
            if (name == "reference")
              r = run_ours(*pl.reference[q.scene], *pl.reference_ws[q.scene], q, seed, phases);
            if (name == "ours+alternate")
              r = run_ours(*pl.alt[q.scene], *pl.alt_ws[q.scene], q, seed, phases);
            if (name == "ompl+simd") r = run_ompl(*pl.simd[q.scene], q, seed, phases);
            if (name == "ompl+fcl") r = run_ompl(*pl.fcl[q.scene], q, seed, phases);
            auto& runs = phases ? timed[name] : bare[name];
            if (runs.empty()) runs.resize(n);
            runs[qi] = r;
          }
        }
        if (!phases) continue;
        // Run i of every pairing is query i with the same seed (the intervals pair them).
        for (auto& [name, runs] : timed)
          for (std::size_t qi = 0; qi < n; ++qi) {
            Run& r = runs[qi];
            // The same seed plans the same path (a clock cap aside, far above these plans).
            const Run& b = bare[name][qi];
            if (b.solved != r.solved || (r.solved && b.cost != r.cost)) ++g_unmatched_runs;
            r.total = b.total;
            out[name][kind].runs.push_back(r);
          }
      }
    }
  }
  return out;
}

// The checkers alone on one scene: seconds per call (median of 5 interleaved passes).
struct CheckRow {
  double simd_state = 0, nobp_state = 0, scalar_state = 0, tree_state = 0;
  double simd_motion = 0, nobp_motion = 0, scalar_motion = 0, tree_motion = 0;
  double valid_states = 0, valid_motions = 0;
  double batch_state = 0, valid_batch = 0;               // valid_many over the same states
  double grid_scalar = 0, grid_one = 0, grid_batch = 0;  // a grid's nodes in rows
  std::array<double, 3> grid_valid{};                    // valid shares of each of those
};

// How many of n verdicts are true, summed as bytes (a bool is one byte, 0 or 1): a loop the
// compiler vectorises. std::count over the bools compiled to 0.3 ns a verdict here, a third of
// what a Light-Dark batch's state costs, where the one-call rows add each verdict in a register.
int count_true(const bool* v, std::size_t n) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(v);
  int sum = 0;
  for (std::size_t i = 0; i < n; ++i) sum += bytes[i];
  return sum;
}

CheckRow run_checks(const ProblemSet& set) {
  const planner::Scene& s = set.scenes[0];
  const pm::SimdChecker simd(s), nobp(s, false), tree(s, pm::SimdChecker::BroadPhase::Tree);
  const pm::ScalarChecker scalar(s);
  const int d = set.single || s.robot.count == 1 ? (s.robot.dims == 2 ? 2 : 3) : 12;
  const double z = s.robot.fixed_z;
  const double res = set.settings.resolution, range = set.settings.range;
  planner::Rng rng(77);
  // States: robot centres uniform over the map, as RRT-Connect samples them.
  std::vector<Eigen::Vector3d> states;
  for (int i = 0; i < kChecks; ++i) {
    Eigen::Vector3d c;
    for (int a = 0; a < 3; ++a) c[a] = rng.uniform(s.bounds.lo[a], s.bounds.hi[a]);
    if (s.robot.dims == 2) c.z() = z;
    states.push_back(c);
  }
  // Motions like the planner's: from a valid configuration, a random direction, up to the range.
  std::vector<std::vector<double>> from, to;
  auto planner = set.make(s, set.settings);
  while (int(from.size()) < kChecks) {
    std::vector<double> a(d), b(d), u(d);
    for (int k = 0; k < d; ++k) {
      const int axis = d == 2 ? k : k % 3;
      a[k] = rng.uniform(s.bounds.lo[axis], s.bounds.hi[axis]);
      u[k] = rng.normal();
    }
    if (!planner->valid(a)) continue;
    double len = 0;
    for (double v : u) len += v * v;
    const double scale = rng.uniform(0, range) / std::sqrt(len);
    for (int k = 0; k < d; ++k) b[k] = a[k] + u[k] * scale;
    from.push_back(a);
    to.push_back(b);
  }
  auto motion = [&](int mode, int i) {
    const auto& a = from[i];
    const auto& b = to[i];
    if (d == 12) {
      if (mode == 2) return scalar.team_motion_valid(a, b, res);
      return (mode == 0 ? simd : mode == 1 ? nobp : tree).team_motion_valid(a, b, res);
    }
    const Eigen::Vector3d ca = centre(a.data(), d, z), cb = centre(b.data(), d, z);
    if (mode == 2) return scalar.motion_valid(ca, cb, res);
    return (mode == 0 ? simd : mode == 1 ? nobp : tree).motion_valid(ca, cb, res);
  };
  auto state = [&](int mode, int i) {
    if (mode == 2) return scalar.valid(states[i]);
    return (mode == 0 ? simd : mode == 1 ? nobp : tree).valid(states[i]);
  };
  // The same states in one batch (valid_many: kLanes states a round, one per lane, or twice as
  // many in float lanes; kBatchReps passes, as one pass takes only microseconds), and the
  // nodes of a regular grid over the map in rows (as the move lattice checks its nodes): 64 x 64
  // in 2-D, 16 x 16 x 16 in 3-D.
  std::vector<double> xs, ys, zs;
  for (const auto& c : states) {
    xs.push_back(c.x());
    ys.push_back(c.y());
    zs.push_back(c.z());
  }
  std::vector<Eigen::Vector3d> grid;
  {
    const int side = s.robot.dims == 2 ? 64 : 16;
    const Eigen::Vector3d lo = s.bounds.lo, step = (s.bounds.hi - s.bounds.lo) / side;
    for (int k = 0; k < (s.robot.dims == 2 ? 1 : side); ++k)
      for (int j = 0; j < side; ++j)
        for (int i = 0; i < side; ++i)
          grid.push_back(
              s.robot.dims == 2
                  ? Eigen::Vector3d(lo.x() + (i + 0.5) * step.x(), lo.y() + (j + 0.5) * step.y(), z)
                  : lo + Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5).cwiseProduct(step));
  }
  std::vector<double> gx, gy, gz;
  for (const auto& c : grid) {
    gx.push_back(c.x());
    gy.push_back(c.y());
    gz.push_back(c.z());
  }
  std::unique_ptr<bool[]> verdicts(new bool[std::max(states.size(), grid.size())]);
  // states 0-3, motions 4-7: SIMD, no bp, scalar, tree; 8: the states in one batch; 9-11: the
  // grid's nodes, scalar, SIMD one call a node, SIMD in one batch
  std::array<std::vector<double>, 12> t;
  CheckRow row;
  for (int pass = 0; pass < 5; ++pass)
    for (int mode : {0, 1, 3, 2}) {  // modes 0 grid (the default), 1 none, 2 scalar, 3 tree
      int valid = 0;
      double t0 = cpu_now();
      if (mode == 0) {
        for (int rep = 0; rep < kBatchReps; ++rep) {
          simd.valid_many(xs.data(), ys.data(), zs.data(), states.size(), verdicts.get());
          valid += count_true(verdicts.get(), std::size_t(kChecks));
        }
        t[8].push_back((cpu_now() - t0) / (double(kBatchReps) * kChecks));
        row.valid_batch = valid / (double(kBatchReps) * kChecks);
        // The grid: scalar, one call a node, one batch.
        const double n = 5.0 * double(grid.size());
        int g[3] = {0, 0, 0};
        t0 = cpu_now();
        for (int rep = 0; rep < 5; ++rep)
          for (const auto& c : grid) g[0] += scalar.valid(c);
        t[9].push_back((cpu_now() - t0) / n);
        t0 = cpu_now();
        for (int rep = 0; rep < 5; ++rep)
          for (const auto& c : grid) g[1] += simd.valid(c);
        t[10].push_back((cpu_now() - t0) / n);
        t0 = cpu_now();
        for (int rep = 0; rep < kBatchReps; ++rep) {
          simd.valid_many(gx.data(), gy.data(), gz.data(), grid.size(), verdicts.get());
          g[2] += count_true(verdicts.get(), grid.size());
        }
        t[11].push_back((cpu_now() - t0) / (double(kBatchReps) * double(grid.size())));
        row.grid_valid = {g[0] / n, g[1] / n, g[2] / (double(kBatchReps) * double(grid.size()))};
        valid = 0;
        t0 = cpu_now();
      }
      for (int rep = 0; rep < 5; ++rep)
        for (int i = 0; i < kChecks; ++i) valid += state(mode, i);
      t[std::size_t(mode)].push_back((cpu_now() - t0) / (5.0 * kChecks));
      row.valid_states = valid / (5.0 * kChecks);
      valid = 0;
      t0 = cpu_now();
      for (int i = 0; i < kChecks; ++i) valid += motion(mode, i);
      t[std::size_t(4 + mode)].push_back((cpu_now() - t0) / kChecks);
      row.valid_motions = valid / double(kChecks);
    }
  row.simd_state = quantile(t[0], 0.5);
  row.nobp_state = quantile(t[1], 0.5);
  row.scalar_state = quantile(t[2], 0.5);
  row.tree_state = quantile(t[3], 0.5);
  row.simd_motion = quantile(t[4], 0.5);
  row.nobp_motion = quantile(t[5], 0.5);
  row.scalar_motion = quantile(t[6], 0.5);
  row.tree_motion = quantile(t[7], 0.5);
  row.batch_state = quantile(t[8], 0.5);
  row.grid_scalar = quantile(t[9], 0.5);
  row.grid_one = quantile(t[10], 0.5);
  row.grid_batch = quantile(t[11], 0.5);
  return row;
}

std::string us(double s) {
  char buf[32];
  if (std::isnan(s)) return "—";
  if (s < 1e-6)
    std::snprintf(buf, sizeof buf, "%.0f ns", s * 1e9);
  else if (s < 1e-4)  // three figures: the Random3D plans differ by tenths of a µs
    std::snprintf(buf, sizeof buf, "%.1f µs", s * 1e6);
  else if (s < 1e-3)
    std::snprintf(buf, sizeof buf, "%.0f µs", s * 1e6);
  else
    std::snprintf(buf, sizeof buf, "%.2f ms", s * 1e3);
  return buf;
}

std::string num(double v, const char* f = "%.0f") {
  if (std::isnan(v)) return "—";
  char buf[32];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace
}  // namespace bench

int main(int argc, char** argv) {
  using namespace bench;
  std::vector<std::string> filters;
  // Every pairing but ours+alternate, which is asked for by name.
  std::set<std::string> pairings(kPairings.begin(), kPairings.end() - 1);
  bool checks = true;
  std::string world_dir = ropras3::sim::world::source_tree() + "/worlds";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--worlds" && i + 1 < argc) {
      world_dir = argv[++i];
      continue;
    }
    if (a == "--pairings" && i + 1 < argc) {
      pairings.clear();
      std::string list = argv[++i];
      for (std::size_t p = 0; p <= list.size();) {
        const std::size_t q = std::min(list.find(',', p), list.size());
        pairings.insert(list.substr(p, q - p));
        p = q + 1;
      }
    } else if (a == "--min-runs" && i + 1 < argc) {  // more runs, e.g. for a profile
      g_min_runs = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--no-checks") {
      checks = false;
    } else {
      filters.push_back(a);
    }
  }
  for (const std::string& p : pairings)
    if (std::find(kPairings.begin(), kPairings.end(), p) == kPairings.end()) {
      std::string known;
      for (const std::string& k : kPairings) known += (known.empty() ? "" : ", ") + k;
      std::fprintf(stderr, "bench_motion: --pairings: unknown pairing '%s' (known: %s)\n",
                   p.c_str(), known.c_str());
      return 2;
    }
  auto wanted = [&](const std::string& name) {
    if (filters.empty()) return true;
    for (const auto& f : filters)
      if (name.find(f) != std::string::npos) return true;
    return false;
  };
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(12345);
  std::printf("load average at start: %s; worlds from %s\n", loadavg().c_str(), world_dir.c_str());
  g_clock = clock_overhead();
  std::printf("thread CPU clock: an empty interval measures %.0f ns (median of 2000)\n",
              1e9 * g_clock);

  std::vector<ProblemSet> sets;
  std::vector<std::string> worlds;
  for (const auto& e : std::filesystem::directory_iterator(world_dir))
    if (e.path().extension() == ".xml") worlds.push_back(e.path().string());
  std::sort(worlds.begin(), worlds.end());
  for (const auto& w : worlds) {
    const std::string name = std::filesystem::path(w).stem().string();
    if (!wanted(name)) continue;
    std::fprintf(stderr, "recording the planner's queries in %s\n", name.c_str());
    sets.push_back(world_problem(w, kHard, kEasy, kSims));
  }
  if (wanted("synthetic_maze"))
    sets.push_back(synthetic_problem(
        "synthetic_maze", [](std::uint64_t s) { return planner::testing::maze_problem(s); }, kHard,
        kEasy, 20));
  for (int n : {100, 400})
    if (wanted("synthetic_random3d_" + std::to_string(n)))
      sets.push_back(synthetic_problem(
          "synthetic_random3d_" + std::to_string(n),
          [n](std::uint64_t s) { return planner::testing::random3d_problem(n, s); }, kHard, kEasy,
          20));
  if (wanted("synthetic_drones12d"))
    sets.push_back(synthetic_problem(
        "synthetic_drones12d", [](std::uint64_t s) { return planner::testing::drones_problem(s); },
        kHard, kEasy, 10));

  std::printf(
      "\n## Problems\n\n| problem | what | dims | range | resolution | recorded | invalid start "
      "or goal | non-trivial | trivial |\n|---|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const auto& s : sets) {
    int easy = 0;
    for (const auto& q : s.queries) easy += q.trivial;
    std::printf("| %s | %s | %zu | %.2f m | %.3f m | %s | %d | %d | %d |\n", s.name.c_str(),
                s.origin.c_str(), s.queries.empty() ? 0 : s.queries[0].start.size(),
                s.settings.range, s.settings.resolution, s.recorded ? num(s.recorded).c_str() : "—",
                s.invalid, int(s.queries.size()) - easy, easy);
  }

  struct Done {
    std::string name;
    std::map<std::string, std::array<Stats, 2>> stats;
    CheckRow checks;
  };
  std::vector<Done> done;
  for (const auto& s : sets) {
    std::fprintf(stderr, "planning %s (%zu queries), load %s\n", s.name.c_str(), s.queries.size(),
                 loadavg().c_str());
    done.push_back({s.name, run_pairings(s, pairings), checks ? run_checks(s) : CheckRow{}});
  }

  for (int kind = 0; kind < 2; ++kind) {
    std::printf(
        "\n## %s queries: thread CPU time per plan, all runs, each total from a run without "
        "phase readings (medians of solved runs for the phases, timed in a twin run, and "
        "costs; the interval: of the median ratio, a bootstrap of the runs in pairs)\n\n",
        kind ? "Trivial (straight-line)" : "Non-trivial");
    std::printf(
        "| problem | pairing | runs | solved | median | p95 | search | simplify | macro | "
        "iterations | tree nodes | states checked | cost before | cost after | vs ours (median) | "
        "95 %% interval | less the clock | search + simplify | vs ours-path (median) | 95 %% "
        "interval "
        "|\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
        "---:|---:|---:|\n");
    for (const Done& d : done) {
      auto it = d.stats.find("ours");
      const double ours_med = it == d.stats.end() ? std::nan("") : it->second[kind].total_q(0.5);
      auto phases = [](const Run& r) { return r.search + r.simplify; };
      const double ours_phases = it == d.stats.end() ? std::nan("") : it->second[kind].med(phases);
      auto path_it = d.stats.find("ours-path");
      const Stats* path_only = path_it == d.stats.end() ? nullptr : &path_it->second[kind];
      for (const std::string& p : kPairings) {
        auto f = d.stats.find(p);
        if (f == d.stats.end() || f->second[kind].runs.empty()) continue;
        const Stats& st = f->second[kind];
        const double med = st.total_q(0.5);
        const bool ompl = p.rfind("ompl", 0) == 0;
        std::printf(
            "| %s | %s | %zu | %.0f %% | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | "
            "%s | %s | %s | %s | %s |\n",
            d.name.c_str(), p.c_str(), st.runs.size(), st.solved(), us(med).c_str(),
            us(st.total_q(0.95)).c_str(), us(st.med([](const Run& r) { return r.search; })).c_str(),
            us(st.med([](const Run& r) { return r.simplify; })).c_str(),
            ompl ? "—" : us(st.med([](const Run& r) { return r.macro; })).c_str(),
            num(st.med([](const Run& r) { return r.iterations; })).c_str(),
            num(st.med([](const Run& r) { return r.nodes; })).c_str(),
            num(st.med([](const Run& r) { return r.states; })).c_str(),
            num(st.med([](const Run& r) { return r.raw_cost; }), "%.1f").c_str(),
            num(st.med([](const Run& r) { return r.cost; }), "%.1f").c_str(),
            p == "ours" ? "1×" : (num(med / ours_med, "%.1f") + "×").c_str(),
            p == "ours" || it == d.stats.end()
                ? "—"
                : median_ratio_interval(st, it->second[kind]).c_str(),
            p == "ours" ? "1×"
                        : (num((med - g_clock) / (ours_med - g_clock), "%.1f") + "×").c_str(),
            p == "ours" ? "1×" : (num(st.med(phases) / ours_phases, "%.1f") + "×").c_str(),
            !ompl || !path_only ? "—" : (num(med / path_only->total_q(0.5), "%.1f") + "×").c_str(),
            !ompl || !path_only ? "—" : median_ratio_interval(st, *path_only).c_str());
      }
    }
  }
  if (checks) {
    std::printf(
        "\n## Checkers alone (median of 5 interleaved passes; SIMD with its default broad phase, "
        "the grid where it fits; `tree`: the same checker with the bounding-volume tree)\n\n");
    std::printf(
        "| problem | state: SIMD | state: tree | state: SIMD, no broad phase | state: scalar | "
        "scalar / SIMD | scalar / SIMD no-bp | motion: SIMD | motion: tree | motion: SIMD, no bp | "
        "motion: scalar | scalar / SIMD | broad-phase gain | valid states | valid motions "
        "|\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (const Done& d : done) {
      const CheckRow& c = d.checks;
      std::printf(
          "| %s | %s | %s | %s | %s | %.1f× | %.1f× | %s | %s | %s | %s | %.1f× | %.1f× | %.0f %% "
          "| %.0f %% |\n",
          d.name.c_str(), us(c.simd_state).c_str(), us(c.tree_state).c_str(),
          us(c.nobp_state).c_str(), us(c.scalar_state).c_str(), c.scalar_state / c.simd_state,
          c.scalar_state / c.nobp_state, us(c.simd_motion).c_str(), us(c.tree_motion).c_str(),
          us(c.nobp_motion).c_str(), us(c.scalar_motion).c_str(), c.scalar_motion / c.simd_motion,
          c.nobp_motion / c.simd_motion, 100 * c.valid_states, 100 * c.valid_motions);
    }
    std::printf(
        "\n## Single states one call each and in one batch (the same states and passes as above; "
        "`batch`: SimdChecker::valid_many over all of them, in 50 passes (kLanes states a round, "
        "twice as many in float lanes in small scenes of boxes, spheres and aligned cylinders); "
        "`grid`: the nodes of a regular grid over the map in rows, 64 x 64 or 16 x 16 x 16)\n\n"
        "| problem | scalar | SIMD, one call a state | SIMD, batch | scalar / one call | "
        "scalar / batch | batch / one call | grid: scalar | grid: one call | grid: batch | "
        "grid: scalar / one call | grid: scalar / batch | grid: valid |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (const Done& d : done) {
      const CheckRow& c = d.checks;
      if (c.valid_batch != c.valid_states || c.grid_valid[1] != c.grid_valid[0] ||
          c.grid_valid[2] != c.grid_valid[0]) {
        std::fprintf(stderr, "%s: the checkers disagree on the share of valid states\n",
                     d.name.c_str());
        return 1;
      }
      std::printf(
          "| %s | %s | %s | %s | %.1f× | %.1f× | %.1f× | %s | %s | %s | %.1f× | %.1f× | %.0f %% "
          "|\n",
          d.name.c_str(), us(c.scalar_state).c_str(), us(c.simd_state).c_str(),
          us(c.batch_state).c_str(), c.scalar_state / c.simd_state, c.scalar_state / c.batch_state,
          c.simd_state / c.batch_state, us(c.grid_scalar).c_str(), us(c.grid_one).c_str(),
          us(c.grid_batch).c_str(), c.grid_scalar / c.grid_one, c.grid_scalar / c.grid_batch,
          100 * c.grid_valid[0]);
    }
  }
  if (g_unmatched_runs > 0)
    std::printf(
        "\n%d runs planned otherwise without their phase readings (their totals are the "
        "untimed twin's)\n",
        g_unmatched_runs);
  std::printf("\nload average at end: %s\n", loadavg().c_str());
  return 0;
}
