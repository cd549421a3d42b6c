#include "planner/motion/reference_settings.h"

#include <limits>

namespace ropras3::planner::motion {

// No wall-clock cap on RRT-Connect: an iteration cap bounds every call instead, since a
// search that ends by the clock would make the same seed and simulation budget plan
// differently on a busy machine. 4000 iterations (about 1 ms) keeps a failing query, e.g.
// towards a target the danger keep-out has cut off, from eating the budget. A world tunes its
// reference planner in <custom>: `rrt_max_iterations`, `rrt_range` (longest tree edge, m) and
// `rrt_extend` (1: a blocked extension keeps its free part). The maze sets all three;
// `ropras3 world reference worlds/maze2d.xml` measures its failure rate with and without them.
RrtSettings reference_rrt_settings(const Scene& scene) {
  RrtSettings s;
  s.max_seconds = 0;
  const TaskParams& p = scene.params;
  s.max_iterations = int(p.extra_or("rrt_max_iterations", 4000, 1, 1e7, true));
  s.range = p.extra_or("rrt_range", s.range, 0, std::numeric_limits<double>::infinity());
  s.extend_to_collision = p.extra_or("rrt_extend", 0, 0, 1, true) != 0;
  return s;
}

}  // namespace ropras3::planner::motion
