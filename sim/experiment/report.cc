#include "sim/experiment/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "sim/experiment/stats.h"

namespace ropras3::sim::experiment {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string field(const json& r, const char* key) {
  const auto it = r.find(key);
  return it == r.end() ? std::string() : it->dump();
}

// A summary number of a record, when it has one (a record edited by hand may not).
std::optional<double> number(const json& r, const char* key) {
  const auto it = r.find(key);
  if (it == r.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}

// A text field of a record, or `fallback` when it lacks one or holds another type.
std::string text(const json& r, const char* key, const std::string& fallback) {
  const auto it = r.find(key);
  return it != r.end() && it->is_string() ? it->get<std::string>() : fallback;
}

}  // namespace

RowKey row_key(const json& r) {
  RowKey k;
  k.name = world_text(r);
  k.world = r.contains("world_hash") ? field(r, "world_hash") : field(r, "world");
  k.set = field(r, "set");
  k.planner = field(r, "planner");
  k.heuristic = heuristic_text(r);
  k.epsilon = field(r, "epsilon");
  k.budget = field(r, "budget");
  k.max_plans = field(r, "max_plans");
  k.particles = field(r, "particles");
  k.seed = field(r, "seed");
  return k;
}

std::string budget_text(const json& b) {
  if (b.is_object()) {
    if (const auto s = b.find("sims"); s != b.end() && s->is_number())
      return fmt::format("{} sims", s->get<double>());
    if (const auto s = b.find("seconds"); s != b.end() && s->is_number())
      return fmt::format("{:g} s", s->get<double>());
  }
  return b.is_null() ? "-" : b.dump();
}

std::string heuristic_text(const json& r) {
  std::string h = r.contains("heuristic") && r["heuristic"].is_string()
                      ? r["heuristic"].get<std::string>()
                      : "-";
  // Records written before the run's identity named the default carry what the episode used.
  if ((h == "default" || h == "-") && r.contains("heuristic_used") &&
      r["heuristic_used"].is_string())
    h = r["heuristic_used"].get<std::string>();
  if (const auto e = number(r, "epsilon"); e && *e != 0) h += fmt::format(" ε={:g}", *e);
  return h;
}

std::string world_text(const json& r) {
  std::string world = r.contains("world") && r["world"].is_string()
                          ? fs::path(r["world"].get<std::string>()).stem().string()
                          : "?";
  if (const auto s = r.find("set"); s != r.end() && s->is_object())
    for (const auto& [k, v] : s->items()) world += fmt::format(" {}={}", k, v.dump());
  return world;
}

namespace {

// The values of one column of a row, for its mean and standard error.
struct Sample {
  std::vector<double> x;
  void add(std::optional<double> v) {
    if (v) x.push_back(*v);
  }
  double mean() const {
    double s = 0;
    for (double v : x) s += v;
    return s / double(x.size());
  }
  // The standard error of the mean: sample standard deviation / sqrt(n); 0 for one value.
  double std_err() const {
    if (x.size() < 2) return 0;
    const double m = mean();
    double ss = 0;
    for (double v : x) ss += (v - m) * (v - m);
    return std::sqrt(ss / double(x.size() - 1) / double(x.size()));
  }
};

struct Row {
  json first;  // a record of the row: its settings, for the row's text
  int n = 0, successes = 0;
  std::map<std::string, int> outcomes;
  Sample total, discounted, steps;
  double plans = 0, plan_seconds = 0;
  long sbmp_calls = 0, sbmp_failures = 0;
  double simulations = 0, plans_with_stats = 0;  // over the trajectories' plan records
};

// Outcomes in the order a reader expects them: successes, then failures, then the rest.
std::vector<std::string> outcome_order(const std::set<std::string>& seen) {
  static const std::vector<std::string> known = {"goal", "captured", "danger", "timeout",
                                                 "unfinished"};
  std::vector<std::string> out;
  for (const std::string& o : known)
    if (seen.count(o)) out.push_back(o);
  for (const std::string& o : seen)
    if (std::find(known.begin(), known.end(), o) == known.end()) out.push_back(o);
  return out;
}

// A CSV cell: quoted when it holds a comma, a quote or a line break.
std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string mean_se(const Sample& s, int decimals) {
  if (s.x.empty()) return "-";
  return fmt::format("{:.{}f} ({:.{}f})", s.mean(), decimals, s.std_err(), decimals);
}

}  // namespace

std::string format_report(const std::vector<json>& records, ReportFormat format) {
  std::map<RowKey, Row> rows;
  std::set<std::string> seen_outcomes;
  for (const json& r : records) {
    Row& row = rows[row_key(r)];
    if (row.n == 0) row.first = r;
    ++row.n;
    const auto success = r.find("success");
    row.successes += success != r.end() && success->is_boolean() && success->get<bool>() ? 1 : 0;
    const auto outcome = r.find("outcome");
    const std::string o =
        outcome != r.end() && outcome->is_string() ? outcome->get<std::string>() : "unrecorded";
    ++row.outcomes[o];
    seen_outcomes.insert(o);
    row.total.add(number(r, "total_reward"));
    row.discounted.add(number(r, "discounted_reward"));
    row.steps.add(number(r, "steps"));
    row.plans += number(r, "plans").value_or(0);
    row.plan_seconds += number(r, "plan_seconds").value_or(0);
    row.sbmp_calls += long(number(r, "sbmp_calls").value_or(0));
    row.sbmp_failures += long(number(r, "sbmp_failures").value_or(0));
    // Simulations per plan, so a row planned at a time budget can be re-run at a fixed --sims.
    if (const auto t = r.find("trajectory"); t != r.end() && t->is_array())
      for (const json& step : *t) {
        if (!step.is_object()) continue;
        const auto plan = step.find("plan");
        if (plan == step.end() || !plan->is_object()) continue;
        if (const auto s = number(*plan, "simulations")) {
          row.simulations += *s;
          row.plans_with_stats += 1;
        }
      }
  }

  // A world name two different files share (or one file edited between runs) gets its hash.
  std::map<std::string, std::set<std::string>> files_of_name;
  for (const auto& [key, row] : rows) files_of_name[world_text(row.first)].insert(key.world);
  auto world_of = [&](const RowKey& key, const Row& row) {
    std::string w = world_text(row.first);
    if (files_of_name[w].size() < 2) return w;
    const std::string hash = text(row.first, "world_hash", "");
    const auto colon = hash.find(':');
    return w + " @" +
           (hash.empty() ? key.world : hash.substr(colon == std::string::npos ? 0 : colon + 1, 8));
  };

  const std::vector<std::string> outcomes = outcome_order(seen_outcomes);
  std::ostringstream out;
  const bool md = format == ReportFormat::Markdown;
  if (md) {
    out << "| world | planner | heuristic | budget | particles | seed | episodes | success % "
           "[95 % CI] | outcomes | E[total reward] (std err) | E[discounted reward] (std err) | "
           "steps (std err) | planning calls ¹ | ms/plan ² | sims/plan | ref. policy fail % |\n";
    out << "|---|---|---|---|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|\n";
  } else {
    out << "world,world_hash,planner,heuristic,epsilon,budget,max_plans,particles,seed,episodes,"
           "success_pct,success_lo_pct,success_hi_pct";
    for (const std::string& o : outcomes) out << ",outcome_" << o;
    out << ",mean_reward,reward_stderr,mean_discounted_reward,discounted_reward_stderr,steps,"
           "steps_stderr,planning_calls,plan_seconds,sims_per_plan,ref_fail_pct\n";
  }
  for (const auto& [key, r] : rows) {
    const json& f = r.first;
    const double n = r.n;
    const Interval ci = wilson_interval(r.successes, r.n);
    const double fail =
        r.sbmp_calls > 0 ? 100.0 * double(r.sbmp_failures) / double(r.sbmp_calls) : 0.0;
    const double sims = r.plans_with_stats > 0 ? r.simulations / r.plans_with_stats : 0.0;
    const double secs = r.plans > 0 ? r.plan_seconds / r.plans : 0.0;
    const std::string planner = text(f, "planner", "?");
    const std::string budget = budget_text(f.value("budget", json()));
    const std::string particles = f.contains("particles") ? field(f, "particles") : "-";
    const std::string seed = f.contains("seed") ? field(f, "seed") : "-";
    const double max_plans = number(f, "max_plans").value_or(0);
    if (md) {
      std::vector<std::string> ends;
      for (const std::string& o : outcomes)
        if (const auto it = r.outcomes.find(o); it != r.outcomes.end())
          ends.push_back(fmt::format("{} {}", it->second, o));
      out << fmt::format(
          "| {} | {} | {} | {} | {} | {} | {} | {:.0f} [{:.0f}, {:.0f}] | {} | {} | {} | {} | "
          "{:.1f} | {:.2f} | {:.0f} | {:.1f} |\n",
          world_of(key, r), planner, heuristic_text(f),
          max_plans > 0 ? fmt::format("{}, ≤ {:g} plans", budget, max_plans) : budget, particles,
          seed, r.n, 100.0 * r.successes / n, 100 * ci.lo, 100 * ci.hi, fmt::join(ends, ", "),
          mean_se(r.total, 1), mean_se(r.discounted, 1), mean_se(r.steps, 1), r.plans / n,
          1e3 * secs, sims, fail);
    } else {
      auto num = [](const Sample& s, bool se) {
        return s.x.empty() ? std::string() : fmt::format("{:.3f}", se ? s.std_err() : s.mean());
      };
      out << fmt::format(
          "{},{},{},{},{},{},{:g},{},{},{},{:.2f},{:.2f},{:.2f}", csv_cell(world_of(key, r)),
          csv_cell(text(f, "world_hash", "")), csv_cell(planner), csv_cell(heuristic_text(f)),
          number(f, "epsilon").value_or(0), csv_cell(budget), max_plans, csv_cell(particles),
          csv_cell(seed), r.n, 100.0 * r.successes / n, 100 * ci.lo, 100 * ci.hi);
      for (const std::string& o : outcomes) {
        const auto it = r.outcomes.find(o);
        out << ',' << (it == r.outcomes.end() ? 0 : it->second);
      }
      out << fmt::format(",{},{},{},{},{},{},{:.2f},{:.6f},{:.1f},{:.2f}\n", num(r.total, false),
                         num(r.total, true), num(r.discounted, false), num(r.discounted, true),
                         num(r.steps, false), num(r.steps, true), r.plans / n, secs, sims, fail);
    }
  }
  if (md && !rows.empty())
    out << "\n¹ planning calls per episode (mean): the paper's \"# episodes\". ² CPU milliseconds "
           "of the planning thread per planning call (mean). Outcomes: how the episodes ended, as "
           "their records name them.\n";
  return out.str();
}

}  // namespace ropras3::sim::experiment
