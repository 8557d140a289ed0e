// `grazing`: rays at 1e-8 to 1e-2 radians to the triangle's plane that hit well inside
// (aimed at barycentrics of at least 0.15). The determinant of Cramer-rule kernels is
// proportional to the sine of that angle, so an absolute epsilon on it (Moller-Trumbore's
// 1e-6) rejects hits that are not near any edge.
//
// Float rounding limits which angles exist: rounding a direction or a vertex of a
// generic plane tilts it by about eps = 2^-24, so below ~1e-5 rad the triangle lies in a
// coordinate plane (its normal axis coordinate exactly 0), where a direction component of
// sin(angle) keeps its relative precision. Generic orientations use the larger angles,
// with the hit point near the world origin so that rounding the origin (eps |o|) moves
// the crossing by far less than the triangle.
#include <cmath>

#include "generators/families.h"
#include "generators/generator.h"
#include "generators/patch_builder.h"

namespace wtcheck {

void make_grazing(std::uint64_t seed, std::uint64_t index, Case& c) {
  using namespace gen;
  Rng r = case_rng(seed, "grazing", index);
  reset_case(c, "grazing", seed, index);
  const double angle = log_uniform(r, -8, -2);
  const double scale = log_uniform(r, -1, 1), dist = scale * r.uniform(0.5, 4);
  const bool axis_plane = angle < 1e-5 || r.coin();
  // Local triangle and a target well inside it.
  const Vec3d l[3] = {Vec3d(0, 0, 0), Vec3d(1, 0, 0), Vec3d(r.uniform(-0.2, 1.2), r.uniform(0.5, 1.5), 0)};
  Triangle local{{to_float(l[0]), to_float(l[1]), to_float(l[2])}};
  const Vec3d q = point_in(local, r, 0.15);
  const double phi = r.uniform(0, 2 * M_PI), side = r.coin() ? 1.0 : -1.0;
  Frame f;
  if (axis_plane) {
    // Normal along axis k; the frame's u, v span the other two axes.
    const int k = int(r.integer(0, 2));
    Vec3d e[3] = {Vec3d(1, 0, 0), Vec3d(0, 1, 0), Vec3d(0, 0, 1)};
    f = {e[(k + 1) % 3], e[(k + 2) % 3], e[k]};
  } else {
    f = random_frame(r);
  }
  // The triangle is placed so that the target lands near the world origin.
  const Vec3d shift(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1));
  const Vec3d in_plane_shift = shift - dot(shift, f.w) * f.w;
  Triangle t;
  for (int i = 0; i < 3; ++i) t[i] = to_float(in_plane_shift + scale * f.to_world(l[i] - q));
  c.triangles.push_back(t);
  const Vec3d target = in_plane_shift;
  const Vec3d d = std::cos(angle) * (std::cos(phi) * f.u + std::sin(phi) * f.v) + side * std::sin(angle) * f.w;
  c.ray.org = to_float(target + (-dist) * d);
  c.ray.dir = to_float(d);
}

}  // namespace wtcheck
