#include "sim/experiment/results.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "sim/experiment/stats.h"

namespace ropras3::sim::experiment {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The fields that make two records part of the same run.
constexpr const char* kIdentityFields[] = {"world", "planner", "heuristic", "budget",
                                           "seed",  "set",     "epsilon"};

std::string describe_mismatch(const json& have, const json& want) {
  for (const char* f : kIdentityFields) {
    if (have.value(f, json()) != want.value(f, json()))
      return fmt::format("{} is {} there but {} now", f, have.value(f, json()).dump(),
                         want.value(f, json()).dump());
  }
  return "";
}

}  // namespace

namespace {
// Results files are regular files: a device (/dev/zero, /dev/full) or a FIFO would be read or
// written without end.
void require_regular(const std::string& path, const char* what) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!ec && fs::exists(st) && !fs::is_regular_file(st))
    throw std::runtime_error(
        fmt::format("{} '{}' is not a regular file (a device, FIFO or folder); {}", what, path,
                    "name a results file (JSON lines)"));
}
}  // namespace

std::vector<json> read_results(const std::string& path) {
  require_regular(path, "results file");
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(
        fmt::format("cannot read results file '{}': {}", path, std::strerror(errno)));
  std::vector<json> out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    try {
      out.push_back(json::parse(line));
    } catch (const json::parse_error& e) {
      throw std::runtime_error(fmt::format("{}:{}: not a JSON record ({})", path, n, e.what()));
    }
    if (!out.back().is_object() || !out.back().contains("episode"))
      throw std::runtime_error(fmt::format("{}:{}: a record needs an \"episode\" field", path, n));
  }
  return out;
}

ResultsFile::ResultsFile(std::string path, json identity)
    : path_(std::move(path)), identity_(std::move(identity)) {
  const fs::path p(path_);
  std::error_code ec;
  if (p.has_parent_path()) fs::create_directories(p.parent_path(), ec);
  require_regular(path_, "--out");
  if (fs::exists(p)) {
    // Keep every complete line; drop a partial last line left by a killed run — but only
    // once every complete line is a record of this run and the partial line starts like one,
    // so a file that is not ours is never cut.
    std::string text;
    {
      std::ifstream in(path_, std::ios::binary);
      std::ostringstream ss;
      ss << in.rdbuf();
      text = ss.str();
    }
    const std::size_t last_newline = text.rfind('\n');
    const std::size_t complete = last_newline == std::string::npos ? 0 : last_newline + 1;
    std::istringstream lines(text.substr(0, complete));
    std::string line;
    int n = 0;
    while (std::getline(lines, line)) {
      ++n;
      if (line.empty()) continue;
      json rec;
      try {
        rec = json::parse(line);
      } catch (const json::parse_error& e) {
        throw std::runtime_error(
            fmt::format("{}:{}: not a JSON record ({}); use another --out", path_, n, e.what()));
      }
      const std::string why = describe_mismatch(rec, identity_);
      if (!why.empty())
        throw std::runtime_error(fmt::format(
            "{} holds a different run ({}); use another --out to keep both", path_, why));
      done_.insert(rec.at("episode").get<int>());
      existing_.push_back(std::move(rec));
    }
    if (complete < text.size()) {
      const std::size_t start = text.find_first_not_of(" \t", complete);
      if (start != std::string::npos && text[start] != '{')
        throw std::runtime_error(
            fmt::format("{}:{}: not a JSON record (an unfinished line that is not one either); "
                        "use another --out",
                        path_, n + 1));
      fs::resize_file(p, complete);
    }
  }
  // Probe writability now, before any episode runs.
  const int fd = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CREAT, 0644);
  if (fd < 0)
    throw std::runtime_error(
        fmt::format("cannot write results file '{}': {}", path_, std::strerror(errno)));
  ::close(fd);
}

void ResultsFile::append(json record) {
  for (const char* f : kIdentityFields)
    if (identity_.contains(f)) record[f] = identity_[f];
  const std::string line = record.dump() + "\n";
  std::lock_guard lock(mutex_);
  const int fd = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CREAT, 0644);
  if (fd < 0)
    throw std::runtime_error(
        fmt::format("cannot write results file '{}': {}", path_, std::strerror(errno)));
  std::size_t off = 0;
  while (off < line.size()) {
    const ssize_t w = ::write(fd, line.data() + off, line.size() - off);
    if (w < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      throw std::runtime_error(fmt::format("writing '{}' failed: {}", path_, std::strerror(err)));
    }
    off += std::size_t(w);
  }
  ::fsync(fd);
  ::close(fd);
  done_.insert(record.at("episode").get<int>());
}

namespace {

struct Row {
  std::string world, planner, heuristic, budget;
  int n = 0, successes = 0;
  double reward_sum = 0, reward_sq = 0, steps_sum = 0, plans_sum = 0;
  long sbmp_calls = 0, sbmp_failures = 0;
  double simulations = 0, plans_with_stats = 0;  // over the trajectories' plan records
};

std::string budget_text(const json& b) {
  if (b.is_object()) {
    if (b.contains("sims")) return fmt::format("{} sims", b["sims"].get<long>());
    if (b.contains("seconds")) return fmt::format("{:g} s", b["seconds"].get<double>());
  }
  return b.dump();
}

}  // namespace

std::string format_report(const std::vector<json>& records, ReportFormat format) {
  std::map<std::tuple<std::string, std::string, std::string, std::string>, Row> rows;
  for (const json& r : records) {
    // Overridden entries (run --set) are part of the row's name: never merged with a plain run.
    std::string world = fs::path(r.value("world", "?")).stem().string();
    if (r.contains("set") && r["set"].is_object())
      for (const auto& [k, v] : r["set"].items()) world += fmt::format(" {}={}", k, v.dump());
    const std::string budget = budget_text(r.value("budget", json()));
    // The ε ablation: epsilon-exploration is a variant of the heuristic.
    std::string heuristic = r.value("heuristic", "-");
    if (r.contains("epsilon")) heuristic += fmt::format(" ε={:g}", r.value("epsilon", 0.0));
    Row& row = rows[{world, r.value("planner", "?"), heuristic, budget}];
    row.world = world;
    row.planner = r.value("planner", "?");
    row.heuristic = heuristic;
    row.budget = budget;
    ++row.n;
    row.successes += r.value("success", false) ? 1 : 0;
    const double reward = r.value("total_reward", 0.0);
    row.reward_sum += reward;
    row.reward_sq += reward * reward;
    row.steps_sum += r.value("steps", 0);
    row.plans_sum += r.value("plans", 0);
    row.sbmp_calls += r.value("sbmp_calls", 0L);
    row.sbmp_failures += r.value("sbmp_failures", 0L);
    // Simulations per plan, so a row planned at a time budget can be re-run at a fixed --sims.
    if (const auto t = r.find("trajectory"); t != r.end() && t->is_array())
      for (const json& step : *t)
        if (const auto plan = step.find("plan");
            plan != step.end() && plan->is_object() && plan->contains("simulations")) {
          row.simulations += plan->value("simulations", 0.0);
          row.plans_with_stats += 1;
        }
  }
  std::ostringstream out;
  const bool md = format == ReportFormat::Markdown;
  if (md) {
    out << "| world | planner | heuristic | budget | sims/plan | runs | # episodes | success % "
           "[95 % CI] | E[total reward] (std err) | steps | ref. policy fail % |\n";
    out << "|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
  } else {
    out << "world,planner,heuristic,budget,sims_per_plan,runs,episodes,success_pct,success_lo_pct,"
           "success_hi_pct,mean_reward,reward_stderr,steps,ref_fail_pct\n";
  }
  for (const auto& [key, r] : rows) {
    const double n = r.n;
    const double mean = r.reward_sum / n;
    const double var = r.n > 1 ? std::max(0.0, (r.reward_sq - n * mean * mean) / (n - 1)) : 0.0;
    const double se = std::sqrt(var / n);
    const double fail =
        r.sbmp_calls > 0 ? 100.0 * double(r.sbmp_failures) / double(r.sbmp_calls) : 0.0;
    const Interval ci = wilson_interval(r.successes, r.n);
    const double sims = r.plans_with_stats > 0 ? r.simulations / r.plans_with_stats : 0.0;
    if (md) {
      out << fmt::format(
          "| {} | {} | {} | {} | {:.0f} | {} | {:.0f} | {:.0f} [{:.0f}, {:.0f}] | {:.1f} ({:.1f}) "
          "| "
          "{:.0f} | {:.1f} |\n",
          r.world, r.planner, r.heuristic, r.budget, sims, r.n, r.plans_sum / n,
          100.0 * r.successes / n, 100 * ci.lo, 100 * ci.hi, mean, se, r.steps_sum / n, fail);
    } else {
      out << fmt::format(
          "{},{},{},{},{:.1f},{},{:.2f},{:.2f},{:.2f},{:.2f},{:.3f},{:.3f},{:.2f},{:.2f}\n",
          r.world, r.planner, r.heuristic, r.budget, sims, r.n, r.plans_sum / n,
          100.0 * r.successes / n, 100 * ci.lo, 100 * ci.hi, mean, se, r.steps_sum / n, fail);
    }
  }
  return out.str();
}

}  // namespace ropras3::sim::experiment
