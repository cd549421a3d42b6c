// The `ropras3` CLI: each subcommand lives in its own file and registers itself on the app.
// Errors a user can cause are exceptions with a message; main() catches them once.
#pragma once

#include <CLI/CLI.hpp>

namespace ropras3::cli {

// `ropras3 world …`: one registration per verb.
void add_world_frame(CLI::App& world);
void add_world_inspect(CLI::App& world);    // world_inspect.cc
void add_world_gen(CLI::App& world);        // world_gen.cc
void add_world_reference(CLI::App& world);  // world_reference.cc

// Top-level verbs.
void add_report(CLI::App& app);
void add_bench(CLI::App& app);  // bench.cc: suites
void add_run(CLI::App& app);    // run.cc

// `ropras3 render RESULTS --episode K -o FILE`: replay a recorded episode (tools/cli/render.cc).
void add_render(CLI::App& app);

}  // namespace ropras3::cli
