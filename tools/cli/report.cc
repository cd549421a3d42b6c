// `ropras3 report FILE… [--csv] [--against PLANNER]`: the paper's table from one or
// more results files; with --against, the paired comparison of that planner with each baseline
// (sim/experiment/paired.h).
#include <fmt/format.h>

#include <cstdio>
#include <string>
#include <vector>

#include "sim/experiment/paired.h"
#include "sim/experiment/results.h"
#include "tools/cli/commands.h"

namespace ropras3::cli {

void add_report(CLI::App& app) {
  struct Args {
    std::vector<std::string> files;
    bool csv = false;
    std::string against;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "print # episodes, success %, E[total reward] (std err), steps and ref-policy fail %");
  cmd->add_option("files", args->files, "results files (JSON lines) written by `ropras3 run`")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_flag("--csv", args->csv, "CSV instead of a Markdown table");
  cmd->add_option("--against", args->against,
                  "PLANNER or PLANNER:HEURISTIC (e.g. rop): also the paired comparison with every "
                  "other planner on the same episodes (same world, budget and seed): success "
                  "difference (exact McNemar p, Newcombe 95 % CI), total-reward difference (t CI)");
  cmd->callback([args] {
    std::vector<nlohmann::json> all;
    for (const auto& f : args->files) {
      auto recs = sim::experiment::read_results(f);
      all.insert(all.end(), recs.begin(), recs.end());
    }
    // One order whatever the files' order or sharding: the same records, the same bytes.
    sim::experiment::sort_records(all);
    const auto format =
        args->csv ? sim::experiment::ReportFormat::Csv : sim::experiment::ReportFormat::Markdown;
    std::string text = sim::experiment::format_report(all, format);
    if (!args->against.empty())
      text += "\n" + sim::experiment::format_paired_report(all, args->against, format);
    std::fputs(text.c_str(), stdout);
  });
}

}  // namespace ropras3::cli
