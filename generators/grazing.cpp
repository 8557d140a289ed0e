// `grazing`: rays at 1e-8 to 1e-2 radians to the triangle's plane that hit well inside
// (barycentrics at least 0.15). The determinant of Cramer-rule kernels is proportional
// to the sine of that angle, so an absolute epsilon on it (Moller-Trumbore's 1e-6)
// rejects hits that are not near any edge.
#include <cmath>

#include "generators/families.h"
#include "generators/generator.h"
#include "generators/patch_builder.h"

namespace wtcheck {

void make_grazing(std::uint64_t seed, std::uint64_t index, Case& c) {
  using namespace gen;
  Rng r = case_rng(seed, "grazing", index);
  reset_case(c, "grazing", seed, index);
  const Frame f = random_frame(r);
  const double scale = log_uniform(r, -1, 1);
  IndexedPatch p;
  p.vertices = {Vec3d(0, 0, 0), Vec3d(1, 0, 0), Vec3d(r.uniform(-0.2, 1.2), r.uniform(0.5, 1.5), 0)};
  p.faces = {{0, 1, 2}};
  const Vec3d offset(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1));
  emit(p, place(p, f, scale, offset), c);
  const Vec3d target = point_in(c.triangles[0], r, 0.15);
  const double angle = log_uniform(r, -8, -2);
  const Vec3d in_plane = normalize(r.uniform(-1, 1) * f.u + r.uniform(-1, 1) * f.v);
  const Vec3d d = std::cos(angle) * in_plane + (r.coin() ? 1.0 : -1.0) * std::sin(angle) * f.w;
  const Vec3d origin = target + (-scale * r.uniform(0.5, 4)) * d;
  c.ray.org = to_float(origin);
  c.ray.dir = to_float(d);
}

}  // namespace wtcheck
