// `ropras3 report FILE… [--csv] [--against PLANNER] [--plot DIR]`: the paper's table from one or
// more results files; with --against, the paired comparison of that planner with each baseline
// (sim/experiment/paired.h); with --plot, the figures (tools/plot/report_plots.py).
#include "sim/experiment/report.h"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/experiment/paired.h"
#include "sim/experiment/results.h"
#include "sim/experiment/run_identity.h"
#include "sim/world/world_files.h"
#include "tools/cli/commands.h"

extern char** environ;

namespace ropras3::cli {
namespace fs = std::filesystem;

namespace {

// Writes the report's CSV into `dir` and runs the matplotlib script on it (python3 from
// Debian's python3-matplotlib; tools/setup.sh installs it).
void plot(const std::vector<nlohmann::json>& records, const std::vector<std::string>& files,
          const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw std::runtime_error(fmt::format("--plot {}: cannot create it: {}", dir, ec.message()));
  const std::string csv = (fs::path(dir) / "report.csv").string();
  {
    std::ofstream out(csv);
    out << sim::experiment::format_report(records, sim::experiment::ReportFormat::Csv);
    if (!out) throw std::runtime_error(fmt::format("--plot {}: cannot write {}", dir, csv));
  }
  const std::string script =
      (fs::path(ropras3::sim::world::source_tree()) / "tools" / "plot" / "report_plots.py")
          .string();
  // Debian's python3 (the one python3-matplotlib is for), ahead of any other on PATH (pyenv).
  std::error_code exists_ec;
  const std::string python =
      fs::exists("/usr/bin/python3", exists_ec) ? "/usr/bin/python3" : "python3";
  std::vector<std::string> args = {python, script, csv, dir};
  args.insert(args.end(), files.begin(), files.end());  // for the belief-entropy figure
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (const int err = posix_spawnp(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ))
    throw std::runtime_error(fmt::format("--plot: cannot run {}: {}", python, std::strerror(err)));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(fmt::format(
        "--plot: {} failed (python3-matplotlib installed? tools/setup.sh installs it)", script));
}

}  // namespace

void add_report(CLI::App& app) {
  struct Args {
    std::vector<std::string> files;
    bool csv = false;
    std::string against, plot;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "print one row per run setting: success % [Wilson 95 % CI], outcomes, total and "
      "discounted reward, steps (std errs), planning calls, ms and sims per plan, ref-policy fail "
      "%; runs that differ in any setting are never merged");
  cmd->add_option("files", args->files, "results files (JSON lines) written by `ropras3 run`")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_flag("--csv", args->csv, "CSV instead of a Markdown table");
  cmd->add_option(
      "--against", args->against,
      "PLANNER or PLANNER:HEURISTIC (e.g. rop): also the paired comparison with every "
      "other planner on the same episodes (same world, budget, particles, seed and cap): success "
      "difference (exact McNemar p, Newcombe 95 % CI), total-reward difference (t CI)");
  cmd->add_option("--plot", args->plot,
                  "DIR: also write success and mean reward against planning time per step, one "
                  "panel per world, and one episode's belief entropy per step (PNG and SVG, "
                  "matplotlib)");
  cmd->callback([args] {
    std::vector<sim::experiment::ResultsOf> files;
    // A half-written last line (a run killed mid-write) is skipped, as the run resuming the
    // file drops it, and said.
    std::vector<std::string> skipped;
    for (const auto& f : args->files)
      files.push_back({f, sim::experiment::read_results(f, &skipped)});
    for (const std::string& s : skipped) std::fprintf(stderr, "ropras3 report: %s\n", s.c_str());
    // An episode of a run counts once, however many files repeat it (run_identity.h).
    std::vector<std::string> dropped;
    std::vector<nlohmann::json> all = sim::experiment::unique_episodes(files, dropped);
    for (const std::string& d : dropped) std::fprintf(stderr, "ropras3 report: %s\n", d.c_str());
    // One order whatever the files' order or sharding: the same records, the same bytes.
    sim::experiment::sort_records(all);
    const auto format =
        args->csv ? sim::experiment::ReportFormat::Csv : sim::experiment::ReportFormat::Markdown;
    std::string text = sim::experiment::format_report(all, format);
    if (!args->against.empty())
      text += "\n" + sim::experiment::format_paired_report(all, args->against, format);
    std::fputs(text.c_str(), stdout);
    if (!args->plot.empty()) plot(all, args->files, args->plot);
  });
}

}  // namespace ropras3::cli
