// `ropras3 report FILE… [--csv]`: the paper's table from one or more results files.
#include <cstdio>
#include <string>
#include <vector>

#include "sim/experiment/results.h"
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
    std::vector<nlohmann::json> all;
    for (const auto& f : args->files) {
      auto recs = sim::experiment::read_results(f);
      all.insert(all.end(), recs.begin(), recs.end());
    }
    const std::string table =
        sim::experiment::format_report(all, args->csv ? sim::experiment::ReportFormat::Csv
                                                      : sim::experiment::ReportFormat::Markdown);
    std::fputs(table.c_str(), stdout);
  });
}

}  // namespace ropras3::cli
