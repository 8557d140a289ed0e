// `closed_small`: small closed meshes (tetrahedron, octahedron, icospheres of levels
// 1 to 3: 80, 320, 1280 triangles), outward winding, random rotation, scale and
// placement, rays from random interior points in uniformly random directions: every
// ray must hit (a miss is a leak, as in the paper's Table 2 on a small scale).
#include <cmath>
#include <algorithm>
#include <map>
#include <utility>

#include "generators/families.h"
#include "generators/generator.h"
#include "generators/patch_builder.h"

namespace wtcheck {
namespace {

gen::IndexedPatch tetrahedron() {
  return {{Vec3d(1, 1, 1), Vec3d(1, -1, -1), Vec3d(-1, 1, -1), Vec3d(-1, -1, 1)},
          {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}}};
}

gen::IndexedPatch octahedron() {
  return {{Vec3d(1, 0, 0), Vec3d(-1, 0, 0), Vec3d(0, 1, 0), Vec3d(0, -1, 0), Vec3d(0, 0, 1), Vec3d(0, 0, -1)},
          {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}}};
}

gen::IndexedPatch icosahedron() {
  const double t = (1 + std::sqrt(5.0)) / 2;
  gen::IndexedPatch p;
  p.vertices = {Vec3d(-1, t, 0), Vec3d(1, t, 0), Vec3d(-1, -t, 0), Vec3d(1, -t, 0),
                Vec3d(0, -1, t), Vec3d(0, 1, t), Vec3d(0, -1, -t), Vec3d(0, 1, -t),
                Vec3d(t, 0, -1), Vec3d(t, 0, 1), Vec3d(-t, 0, -1), Vec3d(-t, 0, 1)};
  p.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
             {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
             {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (Vec3d& v : p.vertices) v = gen::normalize(v);
  return p;
}

// Splits every triangle into four, projecting new vertices to the unit sphere.
gen::IndexedPatch subdivide(const gen::IndexedPatch& in) {
  gen::IndexedPatch out{in.vertices, {}};
  std::map<std::pair<int, int>, int> mid;
  auto midpoint = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    auto it = mid.find(key);
    if (it != mid.end()) return it->second;
    out.vertices.push_back(gen::normalize(out.vertices[a] + out.vertices[b]));
    return mid[key] = int(out.vertices.size() - 1);
  };
  for (const auto& f : in.faces) {
    const int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
    out.faces.push_back({f[0], ab, ca});
    out.faces.push_back({f[1], bc, ab});
    out.faces.push_back({f[2], ca, bc});
    out.faces.push_back({ab, bc, ca});
  }
  return out;
}

const gen::IndexedPatch& mesh(int which) {
  static const gen::IndexedPatch meshes[5] = {
      tetrahedron(), octahedron(), subdivide(icosahedron()), subdivide(subdivide(icosahedron())),
      subdivide(subdivide(subdivide(icosahedron())))};
  return meshes[which];
}

}  // namespace

void make_closed_small(std::uint64_t seed, std::uint64_t index, Case& c) {
  using namespace gen;
  Rng r = case_rng(seed, "closed_small", index);
  reset_case(c, "closed_small", seed, index);
  c.topology = Topology::closed;
  const IndexedPatch& p = mesh(int(r.integer(0, 4)));
  const double scale = log_uniform(r, -2, 3);
  const Vec3d centre = scale * log_uniform(r, -1, 2) * unit_vector(r);
  emit(p, place(p, random_frame(r), scale, centre), c);
  // Interior points: within a third of the circumscribed radius (the tetrahedron's
  // inscribed radius is a third of it).
  c.ray.org = to_float(centre + scale * r.uniform(0, 0.3) * unit_vector(r));
  c.ray.dir = to_float(unit_vector(r));
}

}  // namespace wtcheck
