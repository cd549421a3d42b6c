// ropras3: run | bench | report | world | render — the one command-line entry point.
#include <cstdio>
#include <exception>

#include "tools/cli/commands.h"
#include "tools/cli/parse_errors.h"

int main(int argc, char** argv) {
  CLI::App app{"ropras3: a MuJoCo testbed for long-horizon online POMDP planning (ROP-RaS3)"};
  app.name("ropras3");  // else CLI11 takes argv[0], a build path, for the usage lines
  app.set_version_flag("--version", std::string("ropras3 ") + ROPRAS3_VERSION);
  app.require_subcommand(0, 1);

  CLI::App* world = app.add_subcommand("world", "inspect, generate or snapshot world files");
  world->require_subcommand(1);
  ropras3::cli::add_world_frame(*world);
  ropras3::cli::add_world_inspect(*world);
  ropras3::cli::add_world_gen(*world);
  ropras3::cli::add_world_reference(*world);
  ropras3::cli::add_run(app);
  ropras3::cli::add_bench(app);
  ropras3::cli::add_report(app);
  ropras3::cli::add_render(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line naming the flag and where the flags are listed, not the whole help.
    std::fprintf(stderr, "%s\n", ropras3::cli::one_line_error(app, e).c_str());
    return e.get_exit_code();
  } catch (const std::exception& e) {
    // Subcommands run inside parse(); anything a user can cause ends here as one message.
    std::fprintf(stderr, "ropras3: %s\n", e.what());
    return 1;
  }
  if (app.get_subcommands().empty()) {
    std::fputs(app.help().c_str(), stdout);
    return 0;
  }
  return 0;
}
