#include "planner/pomdp/model.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace ropras3::planner::pomdp {

Model::Model(const Scene& scene) : scene_(scene) {
  const auto it = scene_.params.extra.find("obs_resolution");
  obs_resolution_ = it != scene_.params.extra.end() ? it->second : scene_.params.step_size;
  if (!(obs_resolution_ > 0))
    throw std::invalid_argument(
        fmt::format("params: obs_resolution must be positive, got {}", obs_resolution_));
}

ObsKey Model::key(const Observation& o) const {
  ObsKey h = o.terminal ? 0x7e3a11ULL : 0x51ULL;
  if (!o.reading) return h;
  for (int i = 0; i < o.n; ++i)
    h = mix_key(h, std::uint64_t(std::llround(o.v[i] / obs_resolution_)));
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
