// libFuzzer target: arbitrary bytes as a results file. Reading it, reporting it, merging it and
// resuming a run on it must each either work or throw a std::exception with a message; never
// crash, hang, leak or hit undefined behaviour (ASan and UBSan are on). Issue 18.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "sim/experiment/report.h"
#include "sim/experiment/results.h"
#include "sim/experiment/run_identity.h"

namespace fs = std::filesystem;
using namespace ropras3::sim::experiment;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // In memory when the machine has /dev/shm: a file per input is the target's main cost.
  static const std::string path =
      ((fs::is_directory("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path()) /
       ("ropras3_fuzz_results_" + std::to_string(::getpid()) + ".jsonl"))
          .string();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try {
    const std::vector<nlohmann::json> records = read_results(path);
    std::vector<std::string> dropped;
    const auto kept = unique_episodes({{path, records}}, dropped);
    (void)format_report(kept, ReportFormat::Markdown);
    (void)format_report(kept, ReportFormat::Csv);
  } catch (const std::exception&) {
  }
  try {
    const nlohmann::json identity = {
        {"world", "w.xml"},        {"planner", "rop"}, {"heuristic", "entropy"},
        {"budget", {{"sims", 2}}}, {"seed", 1},        {"particles", 1000}};
    ResultsFile resumed(path, identity);
    (void)identity_text(identity);
  } catch (const std::exception&) {
  }
  return 0;
}
