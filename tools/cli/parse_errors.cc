#include "tools/cli/parse_errors.h"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>
#include <vector>

namespace ropras3::cli {

namespace {

// The subcommand being parsed when the error came: the deepest one parse() entered.
const CLI::App* deepest(const CLI::App& app, std::string& path) {
  path = "ropras3";  // not argv[0], which CLI11 takes as the app's name: a build path
  const CLI::App* at = &app;
  for (;;) {
    const auto subs = at->get_subcommands();
    if (subs.empty()) return at;
    at = subs.back();
    path += " " + at->get_name();
  }
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// The command's flag nearest to a mistyped one, when one is near ("--buget": "--budget").
std::string nearest_flag(const CLI::App& cmd, const std::string& given) {
  std::string best;
  std::size_t best_d = 3;  // at most two edits away
  for (const CLI::Option* o : cmd.get_options())
    for (const std::string& name : o->get_lnames()) {
      const std::size_t d = edit_distance(given, "--" + name);
      if (d < best_d) best_d = d, best = "--" + name;
    }
  return best;
}

// ExtrasError says "The following argument(s) was/were not expected: A B": the arguments.
std::vector<std::string> extras(const std::string& what) {
  std::vector<std::string> out;
  const auto colon = what.find(": ");
  std::istringstream in(colon == std::string::npos ? what : what.substr(colon + 2));
  for (std::string a; in >> a;) out.push_back(a);
  return out;
}

}  // namespace

std::string one_line_error(const CLI::App& app, const CLI::ParseError& e) {
  std::string path;
  const CLI::App* cmd = deepest(app, path);
  if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {
    std::vector<std::string> what;
    const std::vector<std::string> args = extras(e.what());
    // A bare word beside an unknown flag is most likely its value (CLI11 lists them apart).
    const bool any_flag = std::any_of(args.begin(), args.end(),
                                      [](const std::string& a) { return a.rfind("-", 0) == 0; });
    for (const std::string& a : args) {
      if (any_flag && a.rfind("-", 0) != 0) continue;
      if (a.rfind("-", 0) == 0) {
        const std::string flag = a.substr(0, a.find('='));
        const std::string near = nearest_flag(*cmd, flag);
        what.push_back(fmt::format("unknown flag {}{}", flag,
                                   near.empty() ? "" : fmt::format(" (did you mean {}?)", near)));
      } else if (cmd == &app || !cmd->get_subcommands({}).empty()) {
        std::vector<std::string> names;
        for (const CLI::App* s : cmd->get_subcommands({})) names.push_back(s->get_name());
        what.push_back(fmt::format("unknown command '{}' (valid: {})", a, fmt::join(names, ", ")));
      } else {
        what.push_back(fmt::format("unexpected argument '{}'", a));
      }
    }
    return fmt::format("{}: {}; `{} --help` lists the flags", path, fmt::join(what, "; "), path);
  }
  std::string msg = e.what();
  std::replace(msg.begin(), msg.end(), '\n', ' ');
  if (dynamic_cast<const CLI::ValidationError*>(&e) != nullptr) return path + ": " + msg;
  return fmt::format("{}: {}; `{} --help` says more", path, msg, path);
}

}  // namespace ropras3::cli
