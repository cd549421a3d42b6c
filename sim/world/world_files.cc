#include "sim/world/world_files.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace ropras3::sim::world {

const std::string& source_tree() {
  static const std::string dir = ROPRAS3_SOURCE_DIR;
  return dir;
}
namespace fs = std::filesystem;

std::vector<std::string> committed_world_names() {
  std::vector<std::string> names;
  const fs::path dir = fs::path(source_tree()) / "worlds";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".xml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string resolve_world_file(const std::string& name) {
  if (fs::exists(name) && fs::is_regular_file(name)) return name;
  const fs::path committed = fs::path(source_tree()) / "worlds" / (name + ".xml");
  if (fs::exists(committed)) return committed.string();
  throw std::invalid_argument(fmt::format("unknown world '{}': give an MJCF file or one of: {}",
                                          name, fmt::join(committed_world_names(), ", ")));
}

}  // namespace ropras3::sim::world
