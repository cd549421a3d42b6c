// `ropras3 report FILE… [--csv]`: the paper's table from one or more results files.
#include <cstdio>
#include <string>
#include <vector>

#include "sim/experiment/results.h"
#include "sim/experiment/run_identity.h"
#include "tools/cli/commands.h"

namespace ropras3::cli {

void add_report(CLI::App& app) {
  struct Args {
    std::vector<std::string> files;
    bool csv = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "print # episodes, success %, E[total reward] (std err), steps and ref-policy fail %");
  cmd->add_option("files", args->files, "results files (JSON lines) written by `ropras3 run`")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_flag("--csv", args->csv, "CSV instead of a Markdown table");
  cmd->callback([args] {
    std::vector<sim::experiment::ResultsOf> files;
    for (const auto& f : args->files) files.push_back({f, sim::experiment::read_results(f)});
    // An episode of a run counts once, however many files repeat it (run_identity.h).
    std::vector<std::string> dropped;
    const std::vector<nlohmann::json> all = sim::experiment::unique_episodes(files, dropped);
    for (const std::string& d : dropped) std::fprintf(stderr, "ropras3 report: %s\n", d.c_str());
    const std::string table =
        sim::experiment::format_report(all, args->csv ? sim::experiment::ReportFormat::Csv
                                                      : sim::experiment::ReportFormat::Markdown);
    std::fputs(table.c_str(), stdout);
  });
}

}  // namespace ropras3::cli
