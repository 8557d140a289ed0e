// `axis_ties`: ray directions with zero components and components of equal magnitude,
// where the dominant-axis choice of the shear (and any sign test on direction
// components) ties. A shared-edge pair on a float grid, rays exactly through a point
// of the shared edge or through an interior point.
#include <cmath>

#include "generators/families.h"
#include "generators/generator.h"
#include "generators/patch_builder.h"

namespace wtcheck {

void make_axis_ties(std::uint64_t seed, std::uint64_t index, Case& c) {
  using namespace gen;
  Rng r = case_rng(seed, "axis_ties", index);
  reset_case(c, "axis_ties", seed, index);
  c.topology = Topology::shared_edge;
  auto grid = [&] { return Vec3f(float(r.integer(-512, 512)) * 0x1p-9f, float(r.integer(-512, 512)) * 0x1p-9f,
                                 float(r.integer(-512, 512)) * 0x1p-9f); };
  Vec3f a, b, cc, dd;
  do {
    a = grid(), b = grid(), cc = grid(), dd = grid();
  } while (a == b);
  c.triangles.push_back(Triangle{{a, b, cc}});
  c.triangles.push_back(Triangle{{b, a, dd}});
  // Direction: each component 0 or +-m with one magnitude m, or +-m/2 (still a tie
  // between the two largest when at least two are +-m).
  Vec3f dir;
  do {
    const float m = std::ldexp(1.0f, int(r.integer(-3, 3)));
    for (int k = 0; k < 3; ++k) {
      const int pick = int(r.integer(0, 4));
      dir[k] = pick == 0 ? 0.0f : pick == 4 ? m * 0.5f : (pick % 2 ? m : -m);
      if (pick == 4 && r.coin()) dir[k] = -dir[k];
    }
  } while (dir == Vec3f());
  const Vec3f aim = r.coin() ? a + (float(r.integer(1, 15)) * 0x1p-4f) * (b - a)
                             : 0x1p-2f * (a + a + b + cc);  // interior point of (a, b, c)
  c.ray.dir = dir;
  c.ray.org = aim - std::ldexp(1.0f, int(r.integer(0, 3))) * dir;
}

}  // namespace wtcheck
