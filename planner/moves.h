// Primitive moves and macro actions: the discrete action vocabulary shared by the motion
// core (which fashions macro actions from paths) and the POMDP models (which execute them).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace ropras3::planner {

// One cardinal step of `step_size` along one axis of one robot. Index m moves along axis
// m / 2, forwards when m is even: 0 +x (east), 1 -x (west), 2 +y (north), 3 -y (south),
// 4 +z (up), 5 -z (down). A 2-D robot uses moves 0-3, a 3-D robot 0-5.
using Move = std::uint8_t;
inline constexpr int kMaxMoves = 6;
inline constexpr int move_axis(Move m) {
  return m / 2;
}
inline constexpr int move_sign(Move m) {
  return (m % 2 == 0) ? 1 : -1;
}
inline constexpr Move make_move(int axis, int sign) {
  return Move(2 * axis + (sign > 0 ? 0 : 1));
}
// Built from comparisons, not by a store at the move's axis into a zero vector: a vector load
// right after such a store cannot take its data from it and waits until the store reaches the
// cache (a macro's walk spent a third of its move choice on that load). The same values.
inline Eigen::Vector3d move_delta(Move m, double step) {
  const int axis = move_axis(m);
  const double s = move_sign(m) * step;
  return {axis == 0 ? s : 0.0, axis == 1 ? s : 0.0, axis == 2 ? s : 0.0};
}
const char* move_name(Move m);  // "E", "W", "N", "S", "U", "D"

// A sequence of joint primitive actions. For a team of `robots` robots each step is
// `robots` consecutive Moves (robot 0 first), so moves.size() == steps() * robots.
struct MacroAction {
  int robots = 1;
  std::vector<Move> moves;
  int steps() const { return robots > 0 ? int(moves.size()) / robots : 0; }
  Move at(int step, int robot = 0) const { return moves[std::size_t(step) * robots + robot]; }
  bool operator==(const MacroAction&) const = default;
};

}  // namespace ropras3::planner
