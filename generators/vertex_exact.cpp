// `vertex_exact`: rays that pass exactly through a float vertex of a fan or a
// shared-edge pair: the origin is built so that o + d equals the vertex exactly
// (Sterbenz's lemma, see patch_builder.h); the oracle confirms the vertex category.
// Vertices are where edge-consistent tests can still leak (Figure 1).
#include <cmath>

#include "generators/families.h"
#include "generators/generator.h"
#include "generators/patch_builder.h"

namespace wtcheck {

void make_vertex_exact(std::uint64_t seed, std::uint64_t index, Case& c) {
  using namespace gen;
  Rng r = case_rng(seed, "vertex_exact", index);
  reset_case(c, "vertex_exact", seed, index);
  const bool fan = r.coin();
  c.topology = fan ? Topology::fan : Topology::shared_edge;
  const int k = fan ? int(r.integer(3, 12)) : 2;
  const IndexedPatch p = hub_patch(r, fan, k, 0.3, r.coin() ? 0.0 : r.uniform(-1, 1));
  const double scale = log_uniform(r, -2, 2);
  const Vec3d offset = scale * Vec3d(r.uniform(-8, 8), r.uniform(-8, 8), r.uniform(-8, 8));
  const std::vector<Vec3f> v = place(p, random_frame(r), scale, offset);
  emit(p, v, c);
  // The hub (shared by all) half of the time, else any vertex.
  const int vi = r.coin() ? 0 : int(r.integer(0, int(v.size()) - 1));
  c.ray = ray_exactly_through(v[vi], r, r.uniform(0.05, 0.5), 4 * scale);
}

}  // namespace wtcheck
