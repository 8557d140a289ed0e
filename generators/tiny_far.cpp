// `tiny_far`: a pair of tiny triangles (edges 1e-6 to 1e-2) sharing an edge, 1e2 to 1e7
// away from the ray origin. Section 3.2: for such triangles both products of an edge
// function can round to the same float, which without the double fallback counts as
// a hit far beside the triangle. Rays aim exactly at a vertex, at interior points, just
// beside the pair (one to ten triangle sizes off), and far beside it (1e3 to 1e8 sizes
// off in its plane): Section 3.2's false positives lie "in areas far away from the
// triangle", where the triangle subtends less than about 2^-24 rad in the sheared plane
// and both products of an edge round to the same float. Rays just beside it never
// trigger them (measured: 0 in 100k cases before this mode existed).
#include <algorithm>
#include <cmath>

#include "generators/families.h"
#include "generators/generator.h"
#include "generators/patch_builder.h"

namespace wtcheck {

void make_tiny_far(std::uint64_t seed, std::uint64_t index, Case& c) {
  using namespace gen;
  Rng r = case_rng(seed, "tiny_far", index);
  reset_case(c, "tiny_far", seed, index);
  c.topology = Topology::shared_edge;
  // A triangle smaller than a few float spacings at its distance collapses when its
  // vertices are rounded (the spacing is 2^-23 |x|: a 1e-6 triangle cannot exist 1e2
  // away, a 1e-2 one not 1e7 away), so the size is drawn log-uniformly from
  // [max(1e-6, s_min), max(1e-2, 4 s_min)] with s_min = 16 * 2^-24 * dist.
  const double dist = log_uniform(r, 2, 7);
  const double s_min = std::max(1e-6, 16 * 0x1p-24 * dist), s_max = std::max(1e-2, 4 * s_min);
  const double size = log_uniform(r, std::log10(s_min), std::log10(s_max));
  IndexedPatch p;
  p.vertices = {Vec3d(0, 0, 0), Vec3d(1, 0, 0), Vec3d(r.uniform(0, 1), r.uniform(0.3, 1), 0),
                Vec3d(r.uniform(0, 1), -r.uniform(0.3, 1), r.coin() ? 0.0 : r.uniform(-0.5, 0.5))};
  p.faces = {{0, 1, 2}, {1, 0, 3}};
  const Frame f = random_frame(r);
  const Vec3d centre = dist * unit_vector(r);
  const std::vector<Vec3f> v = place(p, f, size, centre);
  emit(p, v, c);
  const Vec3d origin(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1));
  switch (r.integer(0, 3)) {
    case 0: {  // exactly through a vertex, from 1/2 to 3/2 of its distance
      c.ray = ray_exactly_through(v[r.integer(0, 3)], r, 0.5);
      return;
    }
    case 1:
      c.ray = ray_towards(to_float(origin), to_float(point_in(c.triangles[r.integer(0, 1)], r)));
      return;
    default: {  // just beside (1..10 sizes) or far beside (1e3..1e8 sizes) the pair, in its plane
      const double miss = r.coin() ? log_uniform(r, 0, 1) : log_uniform(r, 3, 8);
      const Vec3d off = size * miss * normalize(r.uniform(-1, 1) * f.u + r.uniform(-1, 1) * f.v);
      c.ray = ray_towards(to_float(origin), to_float(centre + size * f.to_world(Vec3d(0.5, 0, 0)) + off));
      return;
    }
  }
}

}  // namespace wtcheck
