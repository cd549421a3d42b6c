#include "sim/experiment/suite.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "planner/heuristics/targets.h"
#include "planner/solvers/solver.h"
#include "sim/world/world_files.h"

namespace ropras3::sim::experiment {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

fs::path suites_dir() {
  return fs::path(ropras3::sim::world::source_tree()) / "bench" / "suites";
}

// Errors a suite file can cause: "FILE: FIELD: what".
struct Where {
  std::string file;
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw std::invalid_argument(fmt::format("suite file {}: {}: {}", file, field, what));
  }
};

void only_keys(const Where& w, const std::string& field, const json& obj,
               const std::set<std::string>& allowed) {
  for (const auto& [k, v] : obj.items())
    if (!allowed.count(k))
      w.fail(field.empty() ? k : field + "." + k,
             fmt::format("unknown key (valid: {})", fmt::join(allowed, ", ")));
}

int positive_int(const Where& w, const std::string& field, const json& v, int min) {
  if (!v.is_number_integer() || v.get<long long>() < min || v.get<long long>() > 1000000)
    w.fail(field, fmt::format("must be a whole number >= {}, not {}", min, v.dump()));
  return v.get<int>();
}

std::vector<json> list(const Where& w, const std::string& field, const json& obj,
                       const std::string& key, const json& fallback) {
  if (!obj.contains(key)) return {fallback};
  const json& v = obj[key];
  if (!v.is_array() || v.empty())
    w.fail(field + "." + key, "must be a non-empty list, not " + v.dump());
  return std::vector<json>(v.begin(), v.end());
}

std::string name_in(const Where& w, const std::string& field, const json& v,
                    const std::vector<std::string>& valid, const char* what) {
  if (!v.is_string()) w.fail(field, fmt::format("must be a {} name, not {}", what, v.dump()));
  const std::string s = v.get<std::string>();
  if (std::find(valid.begin(), valid.end(), s) == valid.end())
    w.fail(field, fmt::format("unknown {} '{}' (valid: {})", what, s, fmt::join(valid, ", ")));
  return s;
}

planner::solvers::Budget budget_of(const Where& w, const std::string& field, const json& v) {
  if (v.is_number()) {
    const double s = v.get<double>();
    if (!(std::isfinite(s) && s > 0)) w.fail(field, "seconds must be > 0, not " + v.dump());
    return planner::solvers::Budget::time(s);
  }
  if (v.is_object() && v.size() == 1 && v.contains("sims"))
    return planner::solvers::Budget::sims(positive_int(w, field + ".sims", v["sims"], 1));
  if (v.is_object() && v.size() == 1 && v.contains("seconds"))
    return budget_of(w, field, v["seconds"]);
  w.fail(field, "a budget is CPU seconds per plan (a number) or {\"sims\": N}, not " + v.dump());
}

// A file name part from a number: "0.1" -> "0.1", no characters a shell would trip on.
std::string num(double v) {
  return fmt::format("{:g}", v);
}

}  // namespace

int Suite::episodes() const {
  int n = 0;
  for (const SuiteRun& r : runs) n += r.batch.episodes;
  return n;
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  auto whole = [](const std::string& t, int& out) {
    const auto r = std::from_chars(t.data(), t.data() + t.size(), out);
    return !t.empty() && r.ec == std::errc() && r.ptr == t.data() + t.size();
  };
  if (slash == std::string::npos || !whole(text.substr(0, slash), s.index) ||
      !whole(text.substr(slash + 1), s.count) || s.count < 1 || s.index < 0 || s.index >= s.count)
    throw std::invalid_argument(fmt::format(
        "--shard {}: expected I/N with 0 <= I < N (shard I of N, e.g. 0/4 … 3/4)", text));
  return s;
}

std::vector<std::string> committed_suite_names() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(suites_dir(), ec))
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string resolve_suite_file(const std::string& name) {
  std::error_code ec;
  if (fs::is_regular_file(name, ec)) return name;
  const fs::path committed = suites_dir() / (name + ".json");
  if (fs::is_regular_file(committed, ec)) return committed.string();
  throw std::invalid_argument(fmt::format("--suite {}: no such file or committed suite (valid: {})",
                                          name, fmt::join(committed_suite_names(), ", ")));
}

Suite load_suite(const std::string& name_or_file, const std::string& out_dir, const Shard& shard) {
  Suite suite;
  suite.file = resolve_suite_file(name_or_file);
  suite.name = fs::path(suite.file).stem().string();
  const Where w{suite.file};
  json doc;
  {
    std::ifstream in(suite.file);
    if (!in) throw std::invalid_argument(fmt::format("cannot read suite file {}", suite.file));
    try {
      doc = json::parse(in);
    } catch (const json::parse_error& e) {
      throw std::invalid_argument(
          fmt::format("suite file {}: not JSON ({})", suite.file, e.what()));
    }
  }
  if (!doc.is_object()) w.fail("(top level)", "must be an object with \"groups\"");
  only_keys(w, "", doc, {"description", "seed", "episodes", "groups"});
  if (doc.contains("description")) {
    if (!doc["description"].is_string()) w.fail("description", "must be a string");
    suite.description = doc["description"].get<std::string>();
  }
  std::uint64_t seed = 1;
  if (doc.contains("seed")) {
    if (!doc["seed"].is_number_unsigned())
      w.fail("seed", "must be a whole number >= 0, not " + doc["seed"].dump());
    seed = doc["seed"].get<std::uint64_t>();
  }
  const int episodes =
      doc.contains("episodes") ? positive_int(w, "episodes", doc["episodes"], 1) : 1;
  if (!doc.contains("groups") || !doc["groups"].is_array() || doc["groups"].empty())
    w.fail("groups", "must be a non-empty list of run groups");

  std::set<std::string> outs;
  for (std::size_t g = 0; g < doc["groups"].size(); ++g) {
    const json& grp = doc["groups"][g];
    const std::string gf = fmt::format("groups[{}]", g);
    if (!grp.is_object()) w.fail(gf, "must be an object");
    only_keys(w, gf, grp,
              {"worlds", "planners", "heuristics", "budgets", "epsilons", "episodes", "max_plans",
               "particles", "set"});
    if (!grp.contains("worlds")) w.fail(gf + ".worlds", "missing (a list of world names)");
    if (!grp.contains("planners")) w.fail(gf + ".planners", "missing (a list of planners)");
    if (!grp.contains("budgets")) w.fail(gf + ".budgets", "missing (a list of budgets)");
    const int n =
        grp.contains("episodes") ? positive_int(w, gf + ".episodes", grp["episodes"], 1) : episodes;
    const int max_plans =
        grp.contains("max_plans") ? positive_int(w, gf + ".max_plans", grp["max_plans"], 0) : -1;
    const int particles =
        grp.contains("particles") ? positive_int(w, gf + ".particles", grp["particles"], 1) : 1000;
    std::map<std::string, double> overrides;
    if (grp.contains("set")) {
      if (!grp["set"].is_object()) w.fail(gf + ".set", "must be an object of NAME: number");
      for (const auto& [k, v] : grp["set"].items()) {
        if (!v.is_number()) w.fail(gf + ".set." + k, "must be a number, not " + v.dump());
        overrides[k] = v.get<double>();
      }
    }
    const auto worlds = list(w, gf, grp, "worlds", json());
    const auto planners = list(w, gf, grp, "planners", json());
    const auto heuristics = list(w, gf, grp, "heuristics", "default");
    const auto budgets = list(w, gf, grp, "budgets", json());
    const auto epsilons = list(w, gf, grp, "epsilons", 0);
    std::vector<std::string> heuristic_names = planner::heuristics::TargetSampler::kinds();
    heuristic_names.insert(heuristic_names.begin(), "default");
    for (std::size_t i = 0; i < worlds.size(); ++i) {
      const std::string wf = fmt::format("{}.worlds[{}]", gf, i);
      if (!worlds[i].is_string()) w.fail(wf, "must be a world name, not " + worlds[i].dump());
      std::string world_file;
      try {
        world_file = world::resolve_world_file(worlds[i].get<std::string>());
      } catch (const std::invalid_argument& e) {
        w.fail(wf, e.what());
      }
      const std::string stem = fs::path(world_file).stem().string();
      for (std::size_t p = 0; p < planners.size(); ++p) {
        const std::string planner = name_in(w, fmt::format("{}.planners[{}]", gf, p), planners[p],
                                            planner::solvers::solver_names(), "planner");
        for (std::size_t h = 0; h < heuristics.size(); ++h) {
          const std::string heuristic = name_in(w, fmt::format("{}.heuristics[{}]", gf, h),
                                                heuristics[h], heuristic_names, "heuristic");
          for (std::size_t b = 0; b < budgets.size(); ++b) {
            const auto budget = budget_of(w, fmt::format("{}.budgets[{}]", gf, b), budgets[b]);
            for (std::size_t e = 0; e < epsilons.size(); ++e) {
              const std::string ef = fmt::format("{}.epsilons[{}]", gf, e);
              if (!epsilons[e].is_number() || !(epsilons[e].get<double>() >= 0) ||
                  !(epsilons[e].get<double>() <= 1))
                w.fail(ef, "must be a number in [0, 1], not " + epsilons[e].dump());
              const double eps = epsilons[e].get<double>();
              SuiteRun run;
              BatchSettings& s = run.batch;
              s.world = world_file;
              s.overrides = overrides;
              s.episode.planner = planner;
              s.episode.heuristic = heuristic == "default" ? "" : heuristic;
              s.episode.epsilon = eps;
              s.episode.budget = budget;
              s.episode.particles = std::size_t(particles);
              s.episode.max_plans = max_plans;
              s.episodes = n;
              s.seed = seed;
              const std::string budget_name = budget.simulations > 0
                                                  ? fmt::format("{}sims", budget.simulations)
                                                  : num(budget.seconds) + "s";
              std::string file = fmt::format("{}-{}-{}-{}", stem, planner, heuristic, budget_name);
              if (eps != 0) file += "-eps" + num(eps);
              for (const auto& [k, v] : overrides) file += fmt::format("-{}{}", k, num(v));
              if (shard.count > 1) file += fmt::format(".shard-{}-of-{}", shard.index, shard.count);
              if (!outs.insert(file).second)
                w.fail(gf,
                       fmt::format("run {} is listed twice (by this or an earlier group)", file));
              s.out = (fs::path(out_dir) / (file + ".jsonl")).string();
              run.label =
                  fmt::format("{} {} {} {}{}", stem, planner, heuristic,
                              budget.simulations > 0 ? fmt::format("{} sims", budget.simulations)
                                                     : num(budget.seconds) + " s",
                              eps != 0 ? " ε=" + num(eps) : std::string());
              suite.runs.push_back(std::move(run));
            }
          }
        }
      }
    }
  }
  return suite;
}

std::vector<std::vector<int>> shard_episodes(const Suite& suite, const Shard& shard) {
  std::vector<std::vector<int>> out(suite.runs.size());
  long g = 0;
  for (std::size_t r = 0; r < suite.runs.size(); ++r)
    for (int k = 0; k < suite.runs[r].batch.episodes; ++k, ++g)
      if (g % shard.count == shard.index) out[r].push_back(k);
  return out;
}

}  // namespace ropras3::sim::experiment
