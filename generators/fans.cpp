// `fans`: k = 3..64 triangles around a shared hub vertex, closed around it, planar or
// folded into a cone (or randomly folded). Rays aim exactly at the hub, along the
// spokes, and at interior points. The hub is the vertex case that Plucker-style tests
// fail: their edges are consistent but need not meet at the vertex (Figure 1).
#include <cmath>

#include "generators/families.h"
#include "generators/generator.h"
#include "generators/patch_builder.h"

namespace wtcheck {

void make_fans(std::uint64_t seed, std::uint64_t index, Case& c) {
  using namespace gen;
  Rng r = case_rng(seed, "fans", index);
  reset_case(c, "fans", seed, index);
  c.topology = Topology::fan;
  const int k = int(r.integer(3, 64));
  const int shape = int(r.integer(0, 2));  // 0 planar, 1 cone, 2 random folds
  const double cone = r.uniform(-2, 2);
  IndexedPatch p;
  p.vertices.push_back(Vec3d(0, 0, 0));
  for (int i = 0; i < k; ++i) {
    const double th = 2 * M_PI * (i + r.uniform(-0.3, 0.3)) / k, rad = r.uniform(0.3, 1.0);
    const double z = shape == 0 ? 0.0 : shape == 1 ? cone * rad : r.uniform(-1, 1) * rad;
    p.vertices.push_back(Vec3d(rad * std::cos(th), rad * std::sin(th), z));
  }
  for (int i = 0; i < k; ++i) p.faces.push_back({0, 1 + i, 1 + (i + 1) % k});
  const double scale = log_uniform(r, -2, 2);
  const Vec3d offset = scale * Vec3d(r.uniform(-2, 2), r.uniform(-2, 2), r.uniform(-2, 2));
  const std::vector<Vec3f> v = place(p, random_frame(r), scale, offset);
  emit(p, v, c);
  const int mode = int(r.integer(0, 2));
  if (mode == 0) {
    c.ray = ray_exactly_through(v[0], r);
    return;
  }
  const Vec3d hub = to_double(v[0]);
  // A point of a spoke, or of a triangle's interior.
  const Vec3d aim = mode == 1 ? hub + r.uniform(0, 1) * (to_double(v[r.integer(1, k)]) - hub)
                              : point_in(c.triangles[r.integer(0, k - 1)], r);
  c.ray = ray_towards(to_float(around(aim, scale * log_uniform(r, -1, 1), r)), to_float(aim));
}

}  // namespace wtcheck
