// libFuzzer target: arbitrary bytes as a world file. World::load (MuJoCo's compiler, then the
// world-file contract, the task checks and the reachability search) must either give a world
// or throw a std::exception with a message naming the file; never crash, hang, leak or hit
// undefined behaviour in our code (ASan and UBSan are on; MuJoCo itself is Debian's build).
// The file sits in a copy of worlds/ beside models/, so seeds may include the committed
// models as the committed worlds do. Issue 18.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "sim/world/world.h"

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = [] {
    const fs::path root =
        (fs::is_directory("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path()) /
        ("ropras3_fuzz_world_" + std::to_string(::getpid()));
    fs::create_directories(root / "worlds");
    // ../models/… from the world's folder, as in the repository.
    std::error_code ec;
    fs::create_directory_symlink(fs::path(ROPRAS3_SOURCE_DIR) / "models", root / "models", ec);
    return (root / "worlds" / "fuzz.xml").string();
  }();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try {
    const auto world = ropras3::sim::world::World::load(path);
    (void)world.scene().obstacle_count();
  } catch (const std::exception& e) {
    // Every refusal names the file (the CLI prints it as it is).
    if (std::string(e.what()).find(path) == std::string::npos) {
      std::fprintf(stderr, "refusal without the file's name: %s\n", e.what());
      std::abort();
    }
  }
  return 0;
}
