#include "tools/cli/validators.h"

#include <fmt/format.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "sim/world/world_files.h"

namespace ropras3::cli {

namespace {

// The whole text as a T, or nothing: no sign wrapping, no trailing characters, no saturation.
template <class T>
bool parse_exactly(const std::string& text, T& value) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;  // from_chars takes no '+'; a user may write one
  const auto r = std::from_chars(begin, end, value);
  return r.ec == std::errc() && r.ptr == end && begin != end;
}

// A number too large for a double ("1e400") is still a number, just out of range.
bool too_large(const std::string& text) {
  char* end = nullptr;
  errno = 0;
  std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size() && errno == ERANGE;
}

// "abc" is not a number at all; "1.5" is a number but not a whole one.
std::string not_whole(const std::string& text) {
  double d = 0;
  return parse_exactly(text, d) || too_large(text) ? fmt::format("'{}' is not a whole number", text)
                                                   : fmt::format("'{}' is not a number", text);
}

}  // namespace

CLI::Validator whole_number(std::int64_t lo, std::int64_t hi) {
  // A top at an integer type's limit is no bound a user means: below the range, say "≥ lo".
  const bool open_top = hi >= std::numeric_limits<std::int32_t>::max();
  const std::string range = fmt::format("from {} to {}", lo, hi);
  const std::string at_least = open_top ? fmt::format("≥ {}", lo) : range;
  return CLI::Validator(
      [lo, hi, range, at_least](std::string& text) -> std::string {
        std::int64_t v = 0;
        if (!parse_exactly(text, v)) {
          // Digits too many for 64 bits are still a whole number, just out of range.
          double d = 0;
          if (parse_exactly(text, d) && std::isfinite(d) && d == std::floor(d))
            return fmt::format("must be a whole number {}, not {}", d < 0 ? at_least : range, text);
          return not_whole(text);
        }
        if (v < lo) return fmt::format("must be a whole number {}, not {}", at_least, text);
        if (v > hi) return fmt::format("must be a whole number {}, not {}", range, text);
        return {};
      },
      // ">=": the help's columns count bytes, and "≥" is three.
      open_top ? fmt::format("INT >= {}", lo) : fmt::format("INT in {}..{}", lo, hi));
}

CLI::Validator any_uint64() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t v = 0;
        if (text.find('-') == std::string::npos && parse_exactly(text, v)) return {};
        double d = 0;
        if (parse_exactly(text, d) && std::isfinite(d) && d == std::floor(d))
          return fmt::format("must be a whole number from 0 to {}, not {}", UINT64_MAX, text);
        return not_whole(text);
      },
      "UINT64");
}

CLI::Validator number_above(double lo) {
  return CLI::Validator(
      [lo](std::string& text) -> std::string {
        double v = 0;
        if ((!parse_exactly(text, v) && !too_large(text)) || std::isnan(v))
          return fmt::format("'{}' is not a number", text);
        if (!(std::isfinite(v) && v > lo) || too_large(text))
          return fmt::format("must be a finite number > {:g}, not {}", lo, text);
        return {};
      },
      fmt::format("NUMBER > {:g}", lo));
}

CLI::Validator number_in(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        double v = 0;
        if ((!parse_exactly(text, v) && !too_large(text)) || std::isnan(v))
          return fmt::format("'{}' is not a number", text);
        if (!(v >= lo && v <= hi) || too_large(text))
          return fmt::format("must be a number from {:g} to {:g}, not {}", lo, hi, text);
        return {};
      },
      fmt::format("NUMBER in {:g}..{:g}", lo, hi));
}

CLI::Validator world_file() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          text = sim::world::resolve_world_file(text);
          return {};
        } catch (const std::invalid_argument& e) {
          return e.what();
        }
      },
      "WORLD");
}

}  // namespace ropras3::cli
