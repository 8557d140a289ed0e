// `huge_near`: a triangle about a million times larger than the distance from the ray
// origin to it, the ray hitting near the foot of the origin on the plane, far inside.
// A renderer reported artifacts with the watertight test for exactly this: the
// sheared coordinates are huge next to a tiny depth.
#include "generators/families.h"
#include "generators/generator.h"
#include "generators/patch_builder.h"

namespace wtcheck {

void make_huge_near(std::uint64_t seed, std::uint64_t index, Case& c) {
  using namespace gen;
  Rng r = case_rng(seed, "huge_near", index);
  reset_case(c, "huge_near", seed, index);
  const Frame f = random_frame(r);
  const double dist = log_uniform(r, -3, 1), size = 1e6 * dist * r.uniform(0.5, 2);
  const Vec3d origin(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1));
  const Vec3d foot = origin + dist * f.w;
  IndexedPatch p;
  p.vertices = {Vec3d(-1, -1, 0), Vec3d(1.5, -0.8, 0), Vec3d(r.uniform(-0.5, 0.5), 1.2, 0)};
  p.faces = {{0, 1, 2}};
  emit(p, place(p, f, size, foot), c);
  const Vec3d target = foot + dist * r.uniform(0, 10) * (r.uniform(-1, 1) * f.u + r.uniform(-1, 1) * f.v);
  c.ray = ray_towards(to_float(origin), to_float(target));
}

}  // namespace wtcheck
