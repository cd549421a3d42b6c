// `ropras3 bench --suite NAME`: every run of a committed suite (bench/suites/NAME.json), each
// as `ropras3 run` would do it, into one results file per run under --out; re-running resumes
// (finished episodes are skipped). `--shard I/N` runs one shard of the suite's episodes, for a
// cluster job array (tools/cluster/). Named `bench` after the bench/ folder that holds the
// suites; the Google Benchmark programs there are separate executables (bench_*), not verbs.
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "sim/experiment/batch.h"
#include "sim/experiment/paired.h"
#include "sim/experiment/report.h"
#include "sim/experiment/results.h"
#include "sim/experiment/suite.h"
#include "tools/cli/commands.h"
#include "tools/cli/validators.h"

namespace ropras3::cli {
namespace fs = std::filesystem;
namespace ex = sim::experiment;

namespace {

struct BenchArgs {
  std::string suite;
  std::string out;
  std::string shard;
  std::vector<std::string> only;
  int jobs = 0;
  bool dry_run = false;
  bool quiet = false;
};

// --only: a run is selected when its label ("lightdark rop entropy 0.1 s") has every word.
bool selected(const std::string& label, const std::vector<std::string>& only) {
  std::vector<std::string> words;
  for (std::size_t i = 0, j; i < label.size(); i = j + 1) {
    j = label.find(' ', i);
    if (j == std::string::npos) j = label.size();
    words.push_back(label.substr(i, j - i));
  }
  for (const std::string& w : only)
    if (std::find(words.begin(), words.end(), w) == words.end()) return false;
  return true;
}

void bench(const BenchArgs& a) {
  const ex::Shard shard = a.shard.empty() ? ex::Shard{} : ex::parse_shard(a.shard);
  const std::string out_dir =
      !a.out.empty() ? a.out : (fs::path("results") / "suites" / fs::path(a.suite).stem()).string();
  const ex::Suite suite = ex::load_suite(a.suite, out_dir, shard);
  const auto episodes = ex::shard_episodes(suite, shard);
  int mine = 0;
  for (const auto& e : episodes) mine += int(e.size());
  const int jobs = a.jobs > 0 ? a.jobs : int(std::max(1u, std::thread::hardware_concurrency()));
  std::fprintf(stderr, "ropras3 bench: suite %s (%s): %zu runs, %d episodes%s, %d jobs -> %s\n",
               suite.name.c_str(), suite.file.c_str(), suite.runs.size(), suite.episodes(),
               shard.count > 1
                   ? fmt::format(" ({} in shard {}/{})", mine, shard.index, shard.count).c_str()
                   : "",
               jobs, out_dir.c_str());
  if (a.dry_run) {
    for (std::size_t r = 0; r < suite.runs.size(); ++r)
      if (selected(suite.runs[r].label, a.only))
        std::printf("%s\t%zu episodes\t%s\n", suite.runs[r].label.c_str(), episodes[r].size(),
                    suite.runs[r].batch.out.c_str());
    return;
  }
  std::vector<nlohmann::json> all;
  int r_done = 0, ran = 0, skipped = 0;
  for (std::size_t r = 0; r < suite.runs.size(); ++r) {
    if (episodes[r].empty()) continue;  // none of this run's episodes is in the shard
    if (!selected(suite.runs[r].label, a.only)) continue;
    ex::BatchSettings s = suite.runs[r].batch;
    s.only_episodes = episodes[r];
    s.jobs = jobs;
    s.progress = !a.quiet;
    std::fprintf(stderr, "[run %zu/%zu] %s: %zu episodes -> %s\n", r + 1, suite.runs.size(),
                 suite.runs[r].label.c_str(), episodes[r].size(), s.out.c_str());
    const ex::BatchSummary summary = ex::run_batch(s);
    ran += summary.ran;
    skipped += summary.skipped;
    ++r_done;
    all.insert(all.end(), summary.records.begin(), summary.records.end());
  }
  std::fprintf(stderr, "ropras3 bench: %d runs, ran %d episodes (%d already done) -> %s\n", r_done,
               ran, skipped, out_dir.c_str());
  ex::sort_records(all);
  std::fputs(ex::format_report(all, ex::ReportFormat::Markdown).c_str(), stdout);
}

}  // namespace

void add_bench(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "run a suite of experiments (bench/suites/NAME.json: smoke, paper, …)");
  cmd->add_option("--suite", a->suite,
                  "a committed suite's name (bench/suites/NAME.json) or a suite file")
      ->required();
  cmd->add_option("--out", a->out,
                  "folder for the results files, one per run (default results/suites/NAME)");
  cmd->add_option("--shard", a->shard,
                  "I/N: run only shard I (0-based) of N, the suite's episodes dealt round-robin");
  cmd->add_option("--only", a->only,
                  "run only the runs whose label has these words (world, planner, heuristic), "
                  "e.g. --only lightdark --only rop; the rest can run later into the same --out");
  cmd->add_option("--jobs", a->jobs, "episodes in parallel (default: all cores)")
      ->check(whole_number(1, 4096));
  cmd->add_flag("--dry-run", a->dry_run, "list the runs and their results files; run nothing");
  cmd->add_flag("--quiet", a->quiet, "no per-episode progress lines");
  cmd->callback([a] { bench(*a); });
}

}  // namespace ropras3::cli
