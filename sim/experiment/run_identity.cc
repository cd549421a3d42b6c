#include "sim/experiment/run_identity.h"

#include <fmt/format.h>

#include <cstdint>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

namespace ropras3::sim::experiment {
using nlohmann::json;

const std::vector<std::string>& identity_fields() {
  static const std::vector<std::string> fields = {
      "world", "world_hash", "planner", "heuristic", "budget",
      "seed",  "particles",  "epsilon", "max_plans", "set"};
  return fields;
}

std::string model_hash(const mjModel* model) {
  const int size = mj_sizeModel(model);
  std::vector<unsigned char> bytes(std::size_t(size > 0 ? size : 0));
  mj_saveModel(model, nullptr, bytes.data(), size);
  // FNV-1a, 64 bits: a fingerprint against edits, not a defence against forgery.
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char b : bytes) {
    h ^= b;
    h *= 0x100000001b3ULL;
  }
  return fmt::format("fnv1a64:{:016x}", h);
}

namespace {

// The flag (or file) a user changes to change a field.
std::string flag_of(const std::string& field) {
  if (field == "world") return "--world";
  if (field == "world_hash") return "the world file or the models it includes, edited since";
  if (field == "budget") return "--budget or --sims";
  if (field == "max_plans") return "--max-plans";
  if (field == "set") return "--set";
  return "--" + field;
}

}  // namespace

std::string identity_mismatch(const json& record, const json& identity) {
  for (const std::string& f : identity_fields()) {
    const json have = record.value(f, json());
    const json want = identity.value(f, json());
    if (have == want) continue;
    if (have.is_null())
      return fmt::format(
          "{} ({}) is not recorded there (written by an older ropras3) but is {} "
          "now, so its setting cannot be checked",
          f, flag_of(f), want.dump());
    return fmt::format("{} ({}) is {} there but {} now", f, flag_of(f), have.dump(),
                       want.is_null() ? std::string("unset") : want.dump());
  }
  return "";
}

std::string identity_text(const json& record) {
  std::string out;
  for (const std::string& f : identity_fields()) {
    if (!record.contains(f)) continue;
    out += fmt::format("{}{}={}", out.empty() ? "" : " ", f, record[f].dump());
  }
  return out.empty() ? "(no run identity)" : out;
}

}  // namespace ropras3::sim::experiment

namespace ropras3::sim::experiment {

std::vector<json> unique_episodes(const std::vector<ResultsOf>& files,
                                  std::vector<std::string>& dropped) {
  std::vector<json> out;
  std::map<std::pair<std::string, long long>, std::string> first;  // (run, episode) -> file
  // (file, run, first file) -> episodes dropped, in the order met
  std::map<std::tuple<std::string, std::string, std::string>, std::vector<long long>> drops;
  std::vector<std::tuple<std::string, std::string, std::string>> order;
  for (const ResultsOf& f : files)
    for (const json& r : f.records) {
      const std::string run = identity_text(r);
      const json e = r.value("episode", json());
      const long long episode = e.is_number_integer() ? e.get<long long>() : -1;
      const auto [it, fresh] = first.try_emplace({run, episode}, f.file);
      if (fresh) {
        out.push_back(r);
        continue;
      }
      const auto key = std::make_tuple(f.file, run, it->second);
      auto& list = drops[key];
      if (list.empty()) order.push_back(key);
      list.push_back(episode);
    }
  for (const auto& key : order) {
    const auto& [file, run, kept] = key;
    const auto& eps = drops[key];
    dropped.push_back(fmt::format("{}: episode{} {} of run ({}) already in {}; dropped", file,
                                  eps.size() > 1 ? "s" : "", fmt::join(eps, ", "), run, kept));
  }
  return out;
}

}  // namespace ropras3::sim::experiment
