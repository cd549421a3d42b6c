#include "sim/render/still.h"

#include <memory>

namespace ropras3::sim::render {

Image render_still(const world::World& world, const StillOptions& o) {
  const mjModel* m = world.model();
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  if (o.first_keyframe && m->nkey > 0) mj_resetDataKeyframe(m, d.get(), 0);
  mj_forward(m, d.get());
  OffscreenRenderer r(m, o.width, o.height, o.quality);
  mjvCamera cam = make_camera(m, d.get(), o.camera, double(o.width) / o.height);
  if (o.elevation) cam.elevation = *o.elevation;
  return r.render(m, d.get(), cam);
}

}  // namespace ropras3::sim::render
