// `ropras3 world gen random3d …` writes a Random3D variant; `ropras3 world gen mesh …` writes
// one of the models' procedural meshes (models/meshes/*.stl are made by it).
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "sim/world/world_files.h"
#include "sim/worldgen/worldgen.h"
#include "tools/cli/commands.h"
#include "tools/cli/validators.h"

namespace ropras3::cli {
namespace {
namespace fs = std::filesystem;

struct GenArgs {
  sim::worldgen::Random3dSpec spec;
  std::string out;
  std::string kind;
};

void ensure_parent(const fs::path& out) {
  if (out.has_parent_path()) fs::create_directories(out.parent_path());
}

void run_random3d(const GenArgs& a) {
  const fs::path out = fs::absolute(a.out);
  ensure_parent(out);
  const fs::path models = fs::path(ropras3::sim::world::source_tree()) / "models";
  // A relative include keeps committed worlds relocatable with the repository.
  const fs::path rel = fs::relative(models, out.parent_path());
  sim::worldgen::Random3dSpec spec = a.spec;
  spec.name = out.stem().string();
  // MuJoCo 2.2.2 resolves <include> only relative to the main file, so the path must be relative.
  if (rel.empty())
    throw std::runtime_error(
        fmt::format("{}: no relative path from there to {}", out.string(), models.string()));
  const std::string xml = sim::worldgen::generate_random3d(spec, rel.string());
  std::ofstream f(out);
  f << xml;
  if (!f) throw std::runtime_error(fmt::format("{}: cannot write", out.string()));
  fmt::print("wrote {} ({} obstacles, {} dangers, seed {})\n", a.out, spec.obstacles, spec.dangers,
             spec.seed);
}

void run_mesh(const GenArgs& a) {
  ensure_parent(a.out);
  const sim::worldgen::TriMesh mesh =
      a.kind == "drone" ? sim::worldgen::drone_mesh() : sim::worldgen::pillar_mesh();
  sim::worldgen::write_stl(mesh, a.out);
  fmt::print("wrote {} ({} mesh: {} vertices, {} triangles)\n", a.out, a.kind, mesh.vertices.size(),
             mesh.triangles.size());
}

}  // namespace

void add_world_gen(CLI::App& world) {
  auto args = std::make_shared<GenArgs>();
  CLI::App* gen = world.add_subcommand("gen", "generate a world or a model mesh");
  gen->require_subcommand(1);

  CLI::App* r3 = gen->add_subcommand("random3d", "write a seeded Random3D world");
  r3->add_option("--obstacles", args->spec.obstacles, "number of obstacle boxes")
      ->capture_default_str()
      ->check(whole_number(0, 5000));
  r3->add_option("--dangers", args->spec.dangers, "number of danger zones")
      ->capture_default_str()
      ->check(whole_number(0, 500));
  r3->add_option("--landmarks", args->spec.landmarks, "number of landmark regions")
      ->capture_default_str()
      ->check(whole_number(0, 500));
  r3->add_option("--seed", args->spec.seed, "generator seed")
      ->capture_default_str()
      ->check(any_uint64());
  r3->add_option("--min-goal-moves", args->spec.min_goal_moves,
                 "least length of the goal's shortest free path from the spawn, in moves")
      ->capture_default_str()
      ->check(number_in(1, 1000));
  r3->add_option("-o,--out", args->out, "MJCF file to write")->required();
  r3->callback([args] { run_random3d(*args); });

  CLI::App* mesh = gen->add_subcommand("mesh", "write a model mesh as binary STL");
  mesh->add_option("kind", args->kind, "drone | pillar")
      ->required()
      ->check(CLI::IsMember({"drone", "pillar"}));
  mesh->add_option("-o,--out", args->out, "STL file to write")->required();
  mesh->callback([args] { run_mesh(*args); });
}

}  // namespace ropras3::cli
