// bench_motion_nn: nearest neighbours as RRT-Connect uses them, per structure, dimension and
// tree size. A tree grows outwards from one node (each new node a step of at most 1 from a
// random earlier one, as extensions grow it); before every insertion the nearest node to a
// random sample of the whole box is asked for. Reported: nanoseconds per query + insertion,
// averaged over growing the tree to N nodes, and per query alone at N nodes.
//
//   build/bin/bench_motion_nn --benchmark_counters_tabular=true
//
// Structures: ours (planner/motion/nearest.h: SIMD scans of float keys, a bucketed k-d tree
// past 4,096 nodes in 2-D and 3-D), the logarithmic k-d forest it replaced
// (bench_motion_kd_forest.h), nanoflann 1.4's dynamic k-d index (Debian's libnanoflann-dev;
// the same logarithmic design, double keys) and a plain double brute-force scan.
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <memory>
#include <nanoflann.hpp>
#include <string>
#include <vector>

#include "bench/bench_motion_kd_forest.h"
#include "planner/cpu_clock.h"
#include "planner/motion/nearest.h"
#include "planner/random.h"

namespace {

using ropras3::planner::Rng;
using ropras3::planner::motion::KdTree;
using ropras3::planner::motion::NearestNeighbors;

// The planning thread's CPU clock, the one the planner's budgets use.
double cpu_now() {
  return ropras3::planner::thread_cpu_seconds();
}

// The points of a tree grown outwards in a box of side 50, and random queries over the box.
template <int D>
struct Workload {
  std::vector<double> pts, queries;
  Workload(int n, std::uint64_t seed) {
    Rng rng(seed);
    pts.resize(std::size_t(n) * D);
    queries.resize(std::size_t(n) * D);
    for (int k = 0; k < D; ++k) pts[k] = 25;
    for (int i = 1; i < n; ++i) {
      const double* from = &pts[std::size_t(rng.below(std::uint64_t(i))) * D];
      for (int k = 0; k < D; ++k)
        pts[std::size_t(i) * D + k] =
            std::clamp(from[k] + rng.uniform(-1, 1) / std::sqrt(double(D)), 0.0, 50.0);
    }
    for (double& q : queries) q = rng.uniform(0, 50);
  }
};

template <int D>
struct Brute {
  int n = 0;
  void reserve(int) {}
  void clear() { n = 0; }
  void insert(const double*) { ++n; }
  int nearest(const double* pts, const double* q) const {
    int best = 0;
    double bd = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
      double d2 = 0;
      for (int k = 0; k < D; ++k) d2 += (pts[i * D + k] - q[k]) * (pts[i * D + k] - q[k]);
      if (d2 < bd) bd = d2, best = i;
    }
    return best;
  }
};

template <int D>
struct Nanoflann {
  struct Cloud {
    const double* pts = nullptr;
    std::size_t n = 0;
    std::size_t kdtree_get_point_count() const { return n; }
    double kdtree_get_pt(std::size_t i, std::size_t k) const { return pts[i * D + k]; }
    template <class B>
    bool kdtree_get_bbox(B&) const {
      return false;
    }
  };
  using Index =
      nanoflann::KDTreeSingleIndexDynamicAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud,
                                                 D>;
  Cloud cloud;
  std::unique_ptr<Index> index;
  std::size_t capacity = 0;
  void reserve(int c) { capacity = std::size_t(c); }
  void clear() {
    cloud.n = 0;
    index.reset();
  }
  void insert(const double* pts) {
    cloud.pts = pts;
    if (!index)
      index = std::make_unique<Index>(D, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10),
                                      capacity);
    index->addPoints(cloud.n, cloud.n);
    ++cloud.n;
  }
  int nearest(const double*, const double* q) const {
    std::size_t id = 0;
    double d2 = 0;
    nanoflann::KNNResultSet<double> result(1);
    result.init(&id, &d2);
    index->findNeighbors(result, q, nanoflann::SearchParams());
    return int(id);
  }
};

// Grows the tree to n nodes with a query before each insertion; then n queries at full size.
template <class NN, int D>
void run(benchmark::State& state) {
  const int n = int(state.range(0));
  const Workload<D> w(n, 42);
  NN nn;
  nn.reserve(n);
  double grow = 0, query = 0;
  long sink = 0;
  for (auto _ : state) {
    nn.clear();
    const double t0 = cpu_now();
    nn.insert(w.pts.data());
    for (int i = 1; i < n; ++i) {
      sink += nn.nearest(w.pts.data(), &w.queries[std::size_t(i) * D]);
      nn.insert(w.pts.data());
    }
    const double t1 = cpu_now();
    for (int i = 0; i < n; ++i) sink += nn.nearest(w.pts.data(), &w.queries[std::size_t(i) * D]);
    const double t2 = cpu_now();
    grow += t1 - t0;
    query += t2 - t1;
    state.SetIterationTime(t2 - t0);
  }
  benchmark::DoNotOptimize(sink);
  state.counters["grow_ns"] = 1e9 * grow / double(state.iterations()) / n;
  state.counters["query_ns"] = 1e9 * query / double(state.iterations()) / n;
}

template <int D>
void register_dim() {
  const std::string d = std::to_string(D) + "d";
  for (int n : {250, 1000, 2000, 4000, 16000}) {
    auto reg = [&](const char* name, auto fn) {
      benchmark::RegisterBenchmark((std::string(name) + "/" + d).c_str(), fn)
          ->Arg(n)
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond)
          ->MinTime(0.2);
    };
    reg("ours", run<NearestNeighbors<D>, D>);
    reg("kd_forest", run<KdTree<D>, D>);
    reg("nanoflann", run<Nanoflann<D>, D>);
    if (n <= 4000) reg("brute_double", run<Brute<D>, D>);
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_dim<2>();
  register_dim<3>();
  register_dim<12>();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
