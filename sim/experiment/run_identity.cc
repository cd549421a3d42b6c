#include "sim/experiment/run_identity.h"

#include <fmt/format.h>

#include <cstdint>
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

