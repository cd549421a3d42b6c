// bench_motion: the motion core on the committed worlds (the 50 x 50 corridor maze; Random3D
// #1-#4, 50 x 50 x 6 with 100 to 400 boxes; four drones among Drone Tag's pillars), seeded
// start/goal pairs in each (bench_motion_worlds.h), against itself (SIMD against scalar
// checks, broad phase on and off) and against OMPL 1.5's RRTConnect using our scalar checker
// as its state validity checker at our collision resolution and range.
//
//   build/bin/bench_motion            # Google Benchmark output, then the summary table
//
// The summary (markdown, the table of bench/README.md) puts each problem's numbers from one
// run side by side, so ratios stay meaningful on a busy machine.
#include <benchmark/benchmark.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bench_motion_worlds.h"
#include "planner/motion/motion_planner.h"
#include "planner/motion/scalar_checker.h"
#include "planner/motion/simd_checker.h"

namespace {

using namespace ropras3::planner;
using namespace ropras3::planner::motion;
using ropras3::bench::Problem;
// Thread CPU time: the machine's two cores are shared with other builds, and CPU time is what
// the planner itself spends (wall time includes waiting for a core).
double cpu_now() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}
namespace ob = ompl::base;
namespace og = ompl::geometric;

constexpr int kScenes = 5;        // scenes (seeds) per problem
constexpr int kOurPlans = 200;    // plans per problem, ours
constexpr int kOmplPlans = 25;    // plans per problem, OMPL
constexpr double kTimeCap = 1.0;  // seconds per plan, both planners
constexpr int kMotions = 4000;    // motions per checker measurement

struct PlanStats {
  std::vector<double> seconds;
  int solved = 0;
  double median() const { return quantile(0.5); }
  double p95() const { return quantile(0.95); }
  double quantile(double q) const {
    if (seconds.empty()) return 0;
    std::vector<double> s = seconds;
    std::sort(s.begin(), s.end());
    return s[std::min(s.size() - 1, std::size_t(q * double(s.size())))];
  }
  double success() const { return seconds.empty() ? 0 : 100.0 * solved / seconds.size(); }
};

struct CheckStats {
  double seconds = 0;  // one pass over the motion set
  double states = 0;   // states checked in that pass (SIMD lanes included)
};

struct Row {
  PlanStats ours, ompl;
  std::map<std::string, CheckStats> checks;  // simd, simd_no_bp, scalar, batch_simd, batch_scalar
};

struct ProblemSet {
  std::string name;
  std::vector<Problem> problems;
};

// Motions like the planner's: from a random configuration towards another at most `range` away.
struct MotionSet {
  std::vector<std::vector<double>> a, b;
};

MotionSet make_motions(const Problem& p, double range, std::uint64_t seed) {
  Rng rng(seed);
  MotionSet m;
  const Scene& s = p.scene;
  const int d = int(p.start.size());
  for (int i = 0; i < kMotions; ++i) {
    std::vector<double> a(d), b(d);
    for (int k = 0; k < d; ++k) {
      const int axis = d == 2 ? k : k % 3;
      a[k] = rng.uniform(s.bounds.lo[axis] + 0.3, s.bounds.hi[axis] - 0.3);
    }
    double len = 0;
    for (int k = 0; k < d; ++k) {
      b[k] = rng.normal();
      len += b[k] * b[k];
    }
    const double scale = rng.uniform(0, range) / std::sqrt(len);
    for (int k = 0; k < d; ++k) {
      const int axis = d == 2 ? k : k % 3;
      b[k] = std::clamp(a[k] + b[k] * scale, s.bounds.lo[axis] + 0.3, s.bounds.hi[axis] - 0.3);
    }
    m.a.push_back(std::move(a));
    m.b.push_back(std::move(b));
  }
  return m;
}

Eigen::Vector3d centre(const std::vector<double>& q, double z) {
  return {q[0], q[1], q.size() == 2 ? z : q[2]};
}

void bench_ours(benchmark::State& state, const ProblemSet& set, PlanStats& out) {
  std::vector<std::unique_ptr<MotionPlanner>> planners;
  RrtSettings settings;
  settings.max_seconds = kTimeCap;
  for (const Problem& p : set.problems)
    planners.push_back(MotionPlanner::create(p.scene, settings));
  std::vector<std::unique_ptr<MotionPlanner::Workspace>> ws;
  for (auto& p : planners) ws.push_back(p->make_workspace());
  PlanResult r;
  std::uint64_t states = 0;
  double total = 0;
  int i = 0;
  for (auto _ : state) {
    const int k = i % kScenes;
    Rng rng(1000 + i);
    const double t0 = cpu_now();
    planners[k]->plan(set.problems[k].start, set.problems[k].goal, rng, 1000, *ws[k], r);
    const double t = cpu_now() - t0;
    state.SetIterationTime(t);
    out.seconds.push_back(t);
    out.solved += r.solved;
    states += r.states_checked;
    total += t;
    ++i;
  }
  state.counters["median_us"] = out.median() * 1e6;
  state.counters["p95_us"] = out.p95() * 1e6;
  state.counters["success_%"] = out.success();
  state.counters["states/s"] = double(states) / total;
}

// OMPL's RRTConnect with our scalar checker, the same configuration box, range and
// collision resolution (its discrete motion validator samples every `resolution`).
void bench_ompl(benchmark::State& state, const ProblemSet& set, PlanStats& out) {
  struct Setup {
    std::unique_ptr<ScalarChecker> checker;
    ob::SpaceInformationPtr si;
    ob::ProblemDefinitionPtr pdef;
    std::shared_ptr<og::RRTConnect> planner;
  };
  std::vector<Setup> setups;
  for (const Problem& p : set.problems) {
    const int d = int(p.start.size());
    const RrtSettings rs = resolve_settings({}, p.scene, d);
    Setup s;
    s.checker = std::make_unique<ScalarChecker>(p.scene);
    auto space = std::make_shared<ob::RealVectorStateSpace>(d);
    ob::RealVectorBounds bounds(d);
    const Robot& robot = p.scene.robot;
    const Eigen::Vector3d ext =
        robot.shape == RobotShape::Box ? robot.half : Eigen::Vector3d::Constant(robot.radius);
    for (int k = 0; k < d; ++k) {
      const int axis = d == 2 ? k : k % 3;
      bounds.setLow(k, p.scene.bounds.lo[axis] + ext[axis]);
      bounds.setHigh(k, p.scene.bounds.hi[axis] - ext[axis]);
    }
    space->setBounds(bounds);
    s.si = std::make_shared<ob::SpaceInformation>(space);
    const ScalarChecker* c = s.checker.get();
    const double z = robot.fixed_z;
    s.si->setStateValidityChecker([c, d, z](const ob::State* st) {
      const double* v = st->as<ob::RealVectorStateSpace::StateType>()->values;
      if (d == 2) return c->valid({v[0], v[1], z});
      if (d == 3) return c->valid({v[0], v[1], v[2]});
      return c->valid_team(std::span<const double>(v, d));
    });
    s.si->setStateValidityCheckingResolution(rs.resolution / space->getMaximumExtent());
    s.si->setup();
    s.pdef = std::make_shared<ob::ProblemDefinition>(s.si);
    ob::ScopedState<> start(space), goal(space);
    for (int k = 0; k < d; ++k) {
      start[k] = p.start[k];
      goal[k] = p.goal[k];
    }
    s.pdef->setStartAndGoalStates(start, goal);
    s.planner = std::make_shared<og::RRTConnect>(s.si);
    s.planner->setRange(rs.range);
    s.planner->setProblemDefinition(s.pdef);
    s.planner->setup();
    setups.push_back(std::move(s));
  }
  int i = 0;
  for (auto _ : state) {
    Setup& s = setups[i % kScenes];
    s.planner->clear();
    s.pdef->clearSolutionPaths();
    const double t0 = cpu_now();
    const ob::PlannerStatus status =
        s.planner->solve(ob::timedPlannerTerminationCondition(kTimeCap));
    const double t = cpu_now() - t0;
    state.SetIterationTime(t);
    out.seconds.push_back(t);
    out.solved += status == ob::PlannerStatus::EXACT_SOLUTION;
    ++i;
  }
  state.counters["median_us"] = out.median() * 1e6;
  state.counters["p95_us"] = out.p95() * 1e6;
  state.counters["success_%"] = out.success();
}

// One pass over a set of motions per iteration, with the SIMD checker (broad phase on or off)
// or the scalar one; or, for "batch_*", the motions' end states checked one by one.
void bench_check(benchmark::State& state, const ProblemSet& set, const std::string& mode,
                 CheckStats& out) {
  const Problem& p = set.problems[0];
  const int d = int(p.start.size());
  const RrtSettings rs = resolve_settings({}, p.scene, d);
  const MotionSet m = make_motions(p, rs.range, 7);
  const SimdChecker simd(p.scene, mode != "simd_no_bp");
  const ScalarChecker scalar(p.scene);
  const double z = p.scene.robot.fixed_z;
  std::vector<double> xs, ys, zs;
  for (const auto& b : m.b)
    for (int r = 0; r < (d == 12 ? 4 : 1); ++r) {
      xs.push_back(b[3 * r]);
      ys.push_back(b[3 * r + 1]);
      zs.push_back(d == 2 ? z : b[3 * r + 2]);
    }
  std::vector<char> flags(xs.size());
  double seconds = 0, states = 0;
  int passes = 0;
  for (auto _ : state) {
    std::uint64_t lanes = 0;
    int valid = 0;
    const double t0 = cpu_now();
    if (mode == "batch_simd") {
      simd.valid_many(xs.data(), ys.data(), zs.data(), xs.size(),
                      reinterpret_cast<bool*>(flags.data()));
      lanes = xs.size();
      valid = int(std::count(flags.begin(), flags.end(), 1));
    } else if (mode == "batch_scalar") {
      for (std::size_t i = 0; i < xs.size(); ++i) valid += scalar.valid({xs[i], ys[i], zs[i]});
      lanes = xs.size();
    } else {
      for (int i = 0; i < kMotions; ++i) {
        bool ok;
        if (mode == "scalar") {
          ok = d == 12 ? scalar.team_motion_valid(m.a[i], m.b[i], rs.resolution)
                       : scalar.motion_valid(centre(m.a[i], z), centre(m.b[i], z), rs.resolution);
        } else {
          ok = d == 12
                   ? simd.team_motion_valid(m.a[i], m.b[i], rs.resolution, &lanes)
                   : simd.motion_valid(centre(m.a[i], z), centre(m.b[i], z), rs.resolution, &lanes);
        }
        valid += ok;
      }
    }
    const double t = cpu_now() - t0;
    benchmark::DoNotOptimize(valid);
    state.SetIterationTime(t);
    seconds += t;
    states += double(lanes);
    ++passes;
  }
  out.seconds = seconds / passes;
  out.states = states / passes;
  if (out.states > 0) state.counters["states/s"] = out.states / out.seconds;
  state.counters["motions/s"] = kMotions / out.seconds;
}

std::string fmt_us(double s) {
  char buf[32];
  if (s < 1e-3)
    std::snprintf(buf, sizeof buf, "%.0f µs", s * 1e6);
  else
    std::snprintf(buf, sizeof buf, "%.2f ms", s * 1e3);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(12345);
  std::vector<ProblemSet> sets;
  // The committed worlds: the corridor maze, Random3D #1-#4 (100 to 400 boxes) and the four
  // drones among Drone Tag's pillars (a 12-D team).
  for (const char* world :
       {"maze2d", "random3d_1", "random3d_2", "random3d_3", "random3d_4", "dronetag_pillars"})
    sets.push_back({world, ropras3::bench::world_problems(world, kScenes)});

  std::map<std::string, Row> rows;
  for (const ProblemSet& s : sets) {
    Row& row = rows[s.name];
    benchmark::RegisterBenchmark(("plan/ours/" + s.name).c_str(),
                                 [&s, &row](benchmark::State& st) { bench_ours(st, s, row.ours); })
        ->Iterations(kOurPlans)
        ->UseManualTime()
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("plan/ompl/" + s.name).c_str(),
                                 [&s, &row](benchmark::State& st) { bench_ompl(st, s, row.ompl); })
        ->Iterations(kOmplPlans)
        ->UseManualTime()
        ->Unit(benchmark::kMicrosecond);
    for (const char* mode : {"simd", "simd_no_bp", "scalar", "batch_simd", "batch_scalar"}) {
      const std::string m = mode;
      benchmark::RegisterBenchmark(
          ("check/" + m + "/" + s.name).c_str(),
          [&s, &row, m](benchmark::State& st) { bench_check(st, s, m, row.checks[m]); })
          ->Iterations(m == "scalar" || m == "batch_scalar" ? 3 : 10)
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();

  std::printf(
      "\n| problem | ours median | ours p95 | ours solved | OMPL median | OMPL p95 | OMPL solved "
      "| OMPL / ours (median) | SIMD states/s (motions) | SIMD / scalar (motions) | SIMD / "
      "scalar (states) | broad phase gain |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const ProblemSet& s : sets) {
    const Row& r = rows[s.name];
    auto check = [&](const char* m) {
      auto it = r.checks.find(m);
      return it == r.checks.end() ? CheckStats{} : it->second;
    };
    const CheckStats simd = check("simd"), nobp = check("simd_no_bp"), scalar = check("scalar"),
                     bs = check("batch_simd"), bsc = check("batch_scalar");
    if (r.ours.seconds.empty()) continue;  // filtered out
    std::printf(
        "| %s | %s | %s | %.0f %% | %s | %s | %.0f %% | %.1f× | %.0f M | %.1f× | %.1f× | %.1f× |\n",
        s.name.c_str(), fmt_us(r.ours.median()).c_str(), fmt_us(r.ours.p95()).c_str(),
        r.ours.success(), fmt_us(r.ompl.median()).c_str(), fmt_us(r.ompl.p95()).c_str(),
        r.ompl.success(), r.ours.median() > 0 ? r.ompl.median() / r.ours.median() : 0.0,
        simd.seconds > 0 ? simd.states / simd.seconds / 1e6 : 0.0,
        simd.seconds > 0 ? scalar.seconds / simd.seconds : 0.0,
        bs.seconds > 0 ? bsc.seconds / bs.seconds : 0.0,
        simd.seconds > 0 ? nobp.seconds / simd.seconds : 0.0);
  }
  return 0;
}
