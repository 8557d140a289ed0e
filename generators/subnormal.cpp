// `subnormal`: a shared-edge pair or a small fan with coordinates near FLT_MIN and
// below it (scales 2^-149 to 2^-110), the ray origin at the same scale, the direction
// either of the same scale or of order 1. Products of such values underflow in float;
// the paper's argument assumes they do not.
#include <cmath>

#include "generators/families.h"
#include "generators/generator.h"
#include "generators/patch_builder.h"

namespace wtcheck {

void make_subnormal(std::uint64_t seed, std::uint64_t index, Case& c) {
  using namespace gen;
  Rng r = case_rng(seed, "subnormal", index);
  reset_case(c, "subnormal", seed, index);
  const bool fan = r.coin();
  c.topology = fan ? Topology::fan : Topology::shared_edge;
  const int k = fan ? int(r.integer(3, 8)) : 2;
  const IndexedPatch p = hub_patch(r, fan, k, 0.2, r.coin() ? 0.0 : 0.3);
  const double scale = std::ldexp(1.0, int(r.integer(-140, -110)));
  const Vec3d offset = scale * Vec3d(r.uniform(-2, 2), r.uniform(-2, 2), r.uniform(-2, 2));
  const std::vector<Vec3f> v = place(p, random_frame(r), scale, offset);
  emit(p, v, c);
  if (r.integer(0, 2) == 0) {
    c.ray = ray_exactly_through(v[r.integer(0, k)], r, 0.5, 4 * scale);
    return;
  }
  const Vec3d aim = point_in(c.triangles[r.integer(0, k - 1)], r);
  c.ray = ray_towards(to_float(around(aim, scale * r.uniform(0.5, 4), r)), to_float(aim));
  // Half the rays get a direction of order 1 (the same line, rescaled).
  if (r.coin()) {
    const Vec3d d = normalize(Vec3d(c.ray.dir));
    c.ray.dir = to_float(d);
  }
}

}  // namespace wtcheck
