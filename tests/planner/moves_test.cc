// The primitive moves: each is one step along its own axis, forwards for even indices, and
// its delta has exactly zero on the other axes (move_delta is built without a store at the
// axis, see moves.h; its values must be what the index says, signed zeros included).
#include "planner/moves.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace ropras3::planner {
namespace {

TEST(Moves, EachMoveIsOneStepAlongItsOwnAxis) {
  const std::string names = "EWNSUD";
  for (double step : {0.25, 1.0, 3.5e-3}) {
    for (int m = 0; m < kMaxMoves; ++m) {
      const Move move = Move(m);
      const Eigen::Vector3d d = move_delta(move, step);
      const int axis = m / 2;
      const double sign = m % 2 == 0 ? 1.0 : -1.0;
      for (int a = 0; a < 3; ++a) {
        if (a == axis) {
          EXPECT_EQ(d[a], sign * step) << "move " << m << " axis " << a;
        } else {
          EXPECT_EQ(d[a], 0.0) << "move " << m << " axis " << a;
          EXPECT_FALSE(std::signbit(d[a])) << "move " << m << " axis " << a;
        }
      }
      EXPECT_EQ(move_axis(move), axis);
      EXPECT_EQ(move_sign(move), int(sign));
      EXPECT_EQ(make_move(axis, int(sign)), move);
      EXPECT_EQ(std::string(move_name(move)), names.substr(std::size_t(m), 1));
    }
  }
  // A zero step keeps the sign of the move on its axis, as the multiplication gives it.
  EXPECT_TRUE(std::signbit(move_delta(Move(1), 0.0).x()));
  EXPECT_FALSE(std::signbit(move_delta(Move(1), 0.0).y()));
}

}  // namespace
}  // namespace ropras3::planner
