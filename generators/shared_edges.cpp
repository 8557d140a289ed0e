// `shared_edges`: two triangles sharing an edge with opening angles from nearly 0
// (folded flat onto each other) to 180 degrees (planar), with consistent or
// inconsistent winding, and rays aimed at points of the shared edge: exactly (on a
// float grid, as in `edge_aimed`) or within rounding. Shared edges are where kernels
// whose two triangles compute the edge differently (u + v <= 1) leak.
#include <cmath>

#include "generators/families.h"
#include "generators/generator.h"
#include "generators/patch_builder.h"

namespace wtcheck {

void make_shared_edges(std::uint64_t seed, std::uint64_t index, Case& c) {
  using namespace gen;
  Rng r = case_rng(seed, "shared_edges", index);
  reset_case(c, "shared_edges", seed, index);
  c.topology = Topology::shared_edge;
  const bool exact = r.coin();
  auto grid = [&] { return Vec3f(float(r.integer(-1024, 1024)) * 0x1p-10f, float(r.integer(-1024, 1024)) * 0x1p-10f,
                                 float(r.integer(-1024, 1024)) * 0x1p-10f); };
  Vec3f a, b;
  do {
    a = exact ? grid() : to_float(Vec3d(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)));
    b = exact ? grid() : to_float(Vec3d(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)));
  } while (a == b);
  // Frame: e along the edge, p in the first triangle's plane, q its normal.
  const Vec3d e = normalize(Vec3d(b) - Vec3d(a));
  const Vec3d p = normalize(cross(e, unit_vector(r)));
  const Vec3d q = cross(e, p);
  // Opening angle between the two halves: 180 degrees is planar.
  const double open = M_PI * (1.0 - std::pow(r.unit(), 3.0)) * (1 - 1e-6) + 1e-6;
  const Vec3d mid = 0.5 * (Vec3d(a) + Vec3d(b));
  const double len = std::sqrt(dot(Vec3d(b) - Vec3d(a), Vec3d(b) - Vec3d(a)));
  const Vec3f cc = to_float(mid + len * (r.uniform(0.2, 1.0) * p + r.uniform(-0.4, 0.4) * e));
  const Vec3d side = std::cos(open) * p + std::sin(open) * q;
  const Vec3f dd = to_float(mid + len * (r.uniform(0.2, 1.0) * side + r.uniform(-0.4, 0.4) * e));
  c.triangles.push_back(Triangle{{a, b, cc}});
  // Consistent winding traverses the shared edge the other way in the second triangle.
  c.triangles.push_back(r.coin() ? Triangle{{b, a, dd}} : Triangle{{a, b, dd}});
  if (exact) {
    const Vec3f aim = a + (float(r.integer(1, 15)) * 0x1p-4f) * (b - a);
    Vec3f dir;
    do dir = grid();
    while (dir == Vec3f());
    c.ray.dir = dir;
    c.ray.org = aim - std::ldexp(1.0f, int(r.integer(0, 2))) * dir;
  } else {
    const double u = r.uniform(0, 1);
    const Vec3d aim = (1 - u) * Vec3d(a) + u * Vec3d(b);
    c.ray = ray_towards(to_float(around(aim, r.uniform(0.5, 4), r)), to_float(aim));
  }
}

}  // namespace wtcheck
