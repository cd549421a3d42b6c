// Flag validators whose messages a user can act on. CLI11's own ranges print their bounds with
// std::to_string (DBL_MAX as 309 digits, the smallest positive double as "0.000000") and call
// a word that is not a number "not in range"; its integer options wrap "-1" and saturate 2^64.
// These parse the whole text exactly and say which of the two is wrong:
//   --budget: 'abc' is not a number
//   --width: must be a whole number from 16 to 8192, not 9000
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <limits>

namespace ropras3::cli {

// A whole number in [lo, hi] (a top at an int's limit or beyond is said only when passed).
CLI::Validator whole_number(std::int64_t lo,
                            std::int64_t hi = std::numeric_limits<std::int64_t>::max());
// A whole number of the full unsigned 64-bit range (seeds): "-1" and 2^64 are refused.
CLI::Validator any_uint64();
// A finite number > lo.
CLI::Validator number_above(double lo);
// A finite number in [lo, hi].
CLI::Validator number_in(double lo, double hi);

// A world: the name of a committed world (worlds/NAME.xml) or an MJCF file, replaced by the
// file's path, as `run --world` takes it (sim/world/world_files.h).
CLI::Validator world_file();

}  // namespace ropras3::cli
