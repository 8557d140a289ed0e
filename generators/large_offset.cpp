// `large_offset`: a fan or a shared-edge pair of unit size, with the ray origin near it,
// all shifted 1e3 to 1e7 away from the world origin, as the paper's shifted spheres
// (Table 2). World-space edge tests (Plucker) lose the small differences to the large
// common offset; the watertight test translates first. Rays aim exactly at the hub,
// along spokes and at interior points.
#include <cmath>

#include "generators/families.h"
#include "generators/generator.h"
#include "generators/patch_builder.h"

namespace wtcheck {

void make_large_offset(std::uint64_t seed, std::uint64_t index, Case& c) {
  using namespace gen;
  Rng r = case_rng(seed, "large_offset", index);
  reset_case(c, "large_offset", seed, index);
  const bool fan = r.coin();
  c.topology = fan ? Topology::fan : Topology::shared_edge;
  const int k = fan ? int(r.integer(3, 16)) : 2;
  const IndexedPatch p = hub_patch(r, fan, k, 0.2, r.coin() ? 0.0 : r.uniform(-0.5, 0.5));
  const double shift = log_uniform(r, 3, 7);
  const std::vector<Vec3f> v = place(p, random_frame(r), 1.0, shift * unit_vector(r));
  emit(p, v, c);
  const Vec3d hub = to_double(v[0]);
  const int mode = int(r.integer(0, 2));
  if (mode == 0) {
    // Exactly through the hub from about 1 to 4 units away.
    c.ray = ray_exactly_through(v[0], r, r.uniform(1, 4) / shift);
    return;
  }
  const Vec3d aim = mode == 1 ? hub + r.uniform(0, 1) * (to_double(v[r.integer(1, k)]) - hub)
                              : point_in(c.triangles[r.integer(0, k - 1)], r);
  c.ray = ray_towards(to_float(around(aim, r.uniform(0.5, 4), r)), to_float(aim));
}

}  // namespace wtcheck
