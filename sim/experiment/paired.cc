#include "sim/experiment/paired.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <stdexcept>

#include "sim/experiment/report.h"
#include "sim/experiment/stats.h"

namespace ropras3::sim::experiment {
using nlohmann::json;

namespace {

// The sort key: the row's settings, then the episode.
std::pair<RowKey, long> sort_key(const json& r) {
  const auto e = r.find("episode");
  return {row_key(r), e != r.end() && e->is_number_integer() ? e->get<long>() : -1L};
}

// What pairs two runs: every setting of their rows but the planner and its heuristic (world
// file, --set entries, budget, --max-plans, particles and base seed).
RowKey cell_key(const json& r) {
  RowKey k = row_key(r);
  k.planner.clear();
  k.heuristic.clear();
  k.epsilon.clear();
  return k;
}

struct Run {
  std::string planner, heuristic;                    // heuristic with " ε=…" for the ablation
  std::string world, budget;                         // for a user
  std::map<long, std::pair<bool, double>> episodes;  // episode -> (success, total reward)
};

std::string percent(int k, int n) {
  return n > 0 ? fmt::format("{:.0f}", 100.0 * k / n) : "-";
}

}  // namespace

void sort_records(std::vector<json>& records) {
  std::stable_sort(records.begin(), records.end(),
                   [](const json& a, const json& b) { return sort_key(a) < sort_key(b); });
}

std::string format_paired_report(const std::vector<json>& records, const std::string& against,
                                 ReportFormat format) {
  const auto colon = against.find(':');
  const std::string ref_planner = against.substr(0, colon);
  const std::string ref_heuristic = colon == std::string::npos ? "" : against.substr(colon + 1);

  // cell -> (planner, heuristic) -> run
  std::map<RowKey, std::map<std::pair<std::string, std::string>, Run>> cells;
  for (const json& r : records) {
    const RowKey key = cell_key(r);
    const std::string heuristic = heuristic_text(r);
    Run& run = cells[key][{r.value("planner", "?"), heuristic}];
    if (run.episodes.empty()) {
      run.planner = r.value("planner", "?");
      run.heuristic = heuristic;
      run.world = world_text(r);
      run.budget = budget_text(r.value("budget", json()));
    }
    run.episodes[sort_key(r).second] = {r.value("success", false), r.value("total_reward", 0.0)};
  }

  std::ostringstream out;
  const bool md = format == ReportFormat::Markdown;
  if (md) {
    out << "| world | budget | " << ref_planner
        << " | baseline | pairs | success % [95 % CI] | baseline success % [95 % CI] | Δ success "
           "pp [95 % CI] | McNemar p (only "
        << ref_planner << " / only baseline) | Δ E[total reward] [95 % CI] | paired t p |\n";
    out << "|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
  } else {
    out << "world,budget,planner,heuristic,baseline,baseline_heuristic,pairs,success_pct,"
           "success_lo_pct,success_hi_pct,baseline_success_pct,baseline_success_lo_pct,"
           "baseline_success_hi_pct,diff_success_pp,diff_success_lo_pp,diff_success_hi_pp,"
           "mcnemar_p,only_planner,only_baseline,diff_reward,diff_reward_lo,diff_reward_hi,"
           "diff_reward_p\n";
  }
  bool any_reference = false;
  for (const auto& [key, runs] : cells) {
    for (const auto& [rk, ref] : runs) {
      if (ref.planner != ref_planner) continue;
      if (!ref_heuristic.empty() && ref.heuristic != ref_heuristic) continue;
      any_reference = true;
      for (const auto& [bk, base] : runs) {
        if (base.planner == ref_planner) continue;
        PairedOutcomes t;
        std::vector<double> reward_diff;
        for (const auto& [k, a] : ref.episodes) {
          const auto b = base.episodes.find(k);
          if (b == base.episodes.end()) continue;
          if (a.first && b->second.first)
            ++t.both;
          else if (a.first)
            ++t.first_only;
          else if (b->second.first)
            ++t.second_only;
          else
            ++t.neither;
          reward_diff.push_back(a.second - b->second.second);
        }
        const int n = t.n();
        if (n == 0) continue;
        const Interval w1 = wilson_interval(t.both + t.first_only, n);
        const Interval w2 = wilson_interval(t.both + t.second_only, n);
        const Interval d = paired_difference_interval(t);
        const double p = mcnemar_exact_p(t.first_only, t.second_only);
        const MeanDifference m = paired_t_interval(reward_diff);
        const std::string ref_name = fmt::format("{} {}", ref.planner, ref.heuristic);
        const std::string base_name = fmt::format("{} {}", base.planner, base.heuristic);
        if (md) {
          out << fmt::format(
              "| {} | {} | {} | {} | {} | {} [{:.0f}, {:.0f}] | {} [{:.0f}, {:.0f}] | {:+.0f} "
              "[{:+.0f}, {:+.0f}] | {:.3g} ({} / {}) | {:+.1f} [{:+.1f}, {:+.1f}] | {:.3g} |\n",
              ref.world, ref.budget, ref_name, base_name, n, percent(t.both + t.first_only, n),
              100 * w1.lo, 100 * w1.hi, percent(t.both + t.second_only, n), 100 * w2.lo,
              100 * w2.hi, 100 * t.difference(), 100 * d.lo, 100 * d.hi, p, t.first_only,
              t.second_only, m.mean, m.ci.lo, m.ci.hi, m.p);
        } else {
          out << fmt::format(
              "{},{},{},{},{},{},{},{:.2f},{:.2f},{:.2f},{:.2f},{:.2f},{:.2f},{:.2f},{:.2f},{:.2f},"
              "{:.6g},{},{},{:.3f},{:.3f},{:.3f},{:.6g}\n",
              ref.world, ref.budget, ref.planner, ref.heuristic, base.planner, base.heuristic, n,
              100.0 * (t.both + t.first_only) / n, 100 * w1.lo, 100 * w1.hi,
              100.0 * (t.both + t.second_only) / n, 100 * w2.lo, 100 * w2.hi, 100 * t.difference(),
              100 * d.lo, 100 * d.hi, p, t.first_only, t.second_only, m.mean, m.ci.lo, m.ci.hi,
              m.p);
        }
      }
    }
  }
  if (!any_reference)
    throw std::invalid_argument(
        fmt::format("--against {}: no record has planner {}{}", against, ref_planner,
                    ref_heuristic.empty() ? std::string() : " with heuristic " + ref_heuristic));
  return out.str();
}

}  // namespace ropras3::sim::experiment
