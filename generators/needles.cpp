// `needles`: two needle triangles sharing their long edge (a thin quad split along its
// length, planar or slightly folded), aspect ratios 1e3 to 1e8. Needles come from
// finely tessellated wires and hair (the paper's introduction); they mix large and
// small values in every edge function. Rays aim at interior points, at the shared and
// the outer long edges, and exactly at the tips.
#include "generators/families.h"
#include "generators/generator.h"
#include "generators/patch_builder.h"

namespace wtcheck {

void make_needles(std::uint64_t seed, std::uint64_t index, Case& c) {
  using namespace gen;
  Rng r = case_rng(seed, "needles", index);
  reset_case(c, "needles", seed, index);
  c.topology = Topology::shared_edge;
  const double h = 1.0 / log_uniform(r, 3, 8);
  IndexedPatch p;
  p.vertices = {Vec3d(0, 0, 0), Vec3d(1, 0, 0), Vec3d(r.uniform(0.1, 0.9), h, 0),
                Vec3d(r.uniform(0.1, 0.9), -h * r.uniform(0.5, 1.0), r.coin() ? 0.0 : h * r.uniform(-1, 1))};
  p.faces = {{0, 1, 2}, {1, 0, 3}};
  const double scale = log_uniform(r, -1, 1);
  const std::vector<Vec3f> v = place(p, random_frame(r), scale, Vec3d(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)));
  emit(p, v, c);
  const int mode = int(r.integer(0, 3));
  if (mode == 3) {
    c.ray = ray_exactly_through(v[r.integer(0, 1)], r);
    return;
  }
  Vec3d target;
  const double u = r.uniform(0, 1);
  if (mode == 0) target = point_in(c.triangles[r.integer(0, 1)], r);
  if (mode == 1) target = (1 - u) * to_double(v[0]) + u * to_double(v[1]);
  if (mode == 2) target = (1 - u) * to_double(v[0]) + u * to_double(v[r.coin() ? 2 : 3]);
  c.ray = ray_towards(to_float(around(target, scale * log_uniform(r, -1, 1), r)), to_float(target));
}

}  // namespace wtcheck
