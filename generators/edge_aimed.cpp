// `edge_aimed`: two triangles (a, b, c) and (b, a, d) sharing the edge ab with
// consistent winding, planar or folded, each with a random cyclic order of its
// vertices (so every kernel's edge formulas meet the shared edge), and a ray
// aimed at a point of the shared edge.
//
// Half of the cases put the aim point exactly on the edge: a and b lie on the
// grid 2^-10 Z^3 inside [-1, 1]^3, the aim point is a + (j/16)(b - a), the
// direction lies on the same grid, and the origin is aim - 2^k dir; all of this
// is exact in float, so o + 2^k dir is exactly on the edge. The other half uses
// full-precision floats and rounds the aim point, so the ray passes within a
// rounding error of the edge, on either side. The oracle, not this generator,
// decides each pair's category.
#include <cmath>

#include "generators/families.h"
#include "generators/generator.h"
#include "generators/rng.h"

namespace wtcheck {
namespace {

Vec3f grid_point(Rng& rng) {
  auto g = [&] { return float(double(rng.integer(-1024, 1024)) * 0x1p-10); };
  return Vec3f(g(), g(), g());
}

Vec3f float_point(Rng& rng, double r) {
  return Vec3f(float(rng.uniform(-r, r)), float(rng.uniform(-r, r)), float(rng.uniform(-r, r)));
}

Triangle rotated(Vec3f p, Vec3f q, Vec3f r, int k) {
  const Vec3f v[3] = {p, q, r};
  return Triangle{{v[k % 3], v[(k + 1) % 3], v[(k + 2) % 3]}};
}

}  // namespace

void make_edge_aimed(std::uint64_t seed, std::uint64_t index, Case& out) {
  Rng rng = case_rng(seed, "edge_aimed", index);
  const bool exact = rng.coin();
  Vec3f a, b;
  do {
    a = exact ? grid_point(rng) : float_point(rng, 1.0);
    b = exact ? grid_point(rng) : float_point(rng, 1.0);
  } while (a == b);
  // A frame around the edge: u along it, p across it in the patch, q the fold direction.
  const Vec3d ab = Vec3d(b) - Vec3d(a);
  Vec3d helper(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  Vec3d p = cross(ab, helper);
  Vec3d q = cross(ab, p);
  const double lp = std::sqrt(dot(p, p)), lq = std::sqrt(dot(q, q));
  if (lp == 0.0 || lq == 0.0) {
    p = Vec3d(ab[1], -ab[0], 0.0);
    q = cross(ab, p);
  } else {
    p = (1.0 / lp) * p;
    q = (1.0 / lq) * q;
  }
  // Third vertices on opposite sides of the edge; the fold lifts d out of the plane.
  const Vec3d mid = 0.5 * (Vec3d(a) + Vec3d(b));
  const double fold = rng.coin() ? 0.0 : rng.uniform(-1.0, 1.0);
  const Vec3d c = mid + rng.uniform(0.1, 1.0) * p + rng.uniform(-0.5, 0.5) * ab;
  const Vec3d d = mid + (-rng.uniform(0.1, 1.0)) * p + rng.uniform(-0.5, 0.5) * ab + fold * q;
  reset_case(out, "edge_aimed", seed, index);
  out.topology = Topology::shared_edge;
  out.triangles.push_back(rotated(a, b, Vec3f(c), int(rng.integer(0, 2))));
  out.triangles.push_back(rotated(b, a, Vec3f(d), int(rng.integer(0, 2))));
  // The aim point on the edge and a ray through it.
  if (exact) {
    const float s = float(rng.integer(1, 15)) * 0x1p-4f;
    const Vec3f aim = a + s * (b - a);
    Vec3f dir;
    do dir = grid_point(rng);
    while (dir == Vec3f());
    const float scale = std::ldexp(1.0f, int(rng.integer(0, 2)));
    out.ray.org = aim - scale * dir;
    out.ray.dir = dir;
  } else {
    const float s = float(rng.uniform(0.0, 1.0));
    const Vec3f aim = a + s * (b - a);
    const Vec3f from = float_point(rng, 4.0);
    out.ray.org = from;
    out.ray.dir = aim - from;
    if (out.ray.dir == Vec3f()) out.ray.dir = Vec3f(0.0f, 0.0f, 1.0f);
  }
}

}  // namespace wtcheck
