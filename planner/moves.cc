#include "planner/moves.h"

namespace ropras3::planner {

const char* move_name(Move m) {
  static constexpr const char* kNames[kMaxMoves] = {"E", "W", "N", "S", "U", "D"};
  return m < kMaxMoves ? kNames[m] : "?";
}

}  // namespace ropras3::planner
