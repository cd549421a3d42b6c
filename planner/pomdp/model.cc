#include "planner/pomdp/model.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ropras3::planner::pomdp {

Model::Model(const Scene& scene) : scene_(scene) {
  // Readings of one place should share a tree branch: a cell of at least the step, and at
  // least four reading deviations wide, so that noise alone seldom moves a reading into the
  // next cell (Drone Tag: sigma 0.5 gives 2 m cells).
  const double fallback = std::max(scene_.params.step_size, 4 * scene_.params.obs_noise);
  obs_resolution_ = scene_.params.extra_or("obs_resolution", fallback, 1e-9,
                                           std::numeric_limits<double>::infinity());
  // Cells are centred on the lattice the robot moves on (spawn + whole steps), so a reading of
  // a lattice point falls in the middle of its cell, not on a boundary between two.
  // `obs_key_lattice` 0 keys on the absolute grid instead (the old behaviour, for ablations).
  const auto spawns = scene_.regions_of(RegionKind::Spawn);
  if (!spawns.empty() && scene_.params.extra_or("obs_key_lattice", 1, 0, 1, true) != 0)
    key_origin_ = spawns.front()->center;
}

ObsKey Model::key(const Observation& o) const {
  ObsKey h = o.terminal ? 0x7e3a11ULL : 0x51ULL;
  if (!o.reading) return h;
  for (int i = 0; i < o.n; ++i) {
    const double origin = i < 3 ? key_origin_[i] : 0.0;
    h = mix_key(h, std::uint64_t(std::llround((o.v[i] - origin) / obs_resolution_)));
  }
  return h;
}

void Model::reseed(State& s, const Observation& o, Rng& rng) const {
  for (int a = 0; a < o.n; ++a) s.x[a] = o.v[a] + rng.normal(0, scene_.params.obs_noise);
}

MacroStep Model::step_macro(const State& s, const MacroAction& a, Rng& rng) const {
  MacroStep out;
  out.next = s;
  double gk = 1;
  const double gamma = discount();
  const int n = a.steps();
  const int r = a.robots;
  for (int k = 0; k < n && !out.next.terminal; ++k) {
    const Step st =
        step(out.next, std::span<const Move>(a.moves.data() + std::size_t(k) * r, r), rng);
    out.reward += gk * st.reward;
    gk *= gamma;
    out.next = st.next;
    if (st.obs.reading) out.last_reading = st.obs;
    ++out.steps;
  }
  Observation summary = out.last_reading;
  summary.terminal = out.next.terminal;
  out.key = key(summary);
  return out;
}

}  // namespace ropras3::planner::pomdp
