// CLI11's parse errors as one line a user can act on, instead of the whole help: the command,
// what was wrong ("unknown flag --buget (did you mean --budget?)"), and where the flags are
// listed.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace ropras3::cli {

// `app` is the top-level app after parse() threw `e`; the message names the subcommand that
// was being parsed ("ropras3 run: …").
std::string one_line_error(const CLI::App& app, const CLI::ParseError& e);

}  // namespace ropras3::cli
