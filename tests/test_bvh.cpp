// The BVH and its traversals: structure, agreement with a brute-force closest hit,
// closed procedural spheres, and the interior_visibility leak counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "bvh/bvh.h"
#include "bvh/traversal.h"
#include "judge/patch_topology.h"
#include "generators/rng.h"
#include "kernels/registry.h"
#include "mesh_files/mesh_files.h"
#include "scene/effects.h"
#include "scene/meshes.h"

namespace wtcheck {
namespace {

std::vector<Triangle> soup(std::size_t n, std::uint64_t seed) {
  Rng r(seed);
  std::vector<Triangle> out(n);
  for (Triangle& t : out) {
    const Vec3f c(float(r.uniform(-10, 10)), float(r.uniform(-10, 10)), float(r.uniform(-10, 10)));
    for (int v = 0; v < 3; ++v)
      t[v] = c + Vec3f(float(r.uniform(-1, 1)), float(r.uniform(-1, 1)), float(r.uniform(-1, 1)));
  }
  return out;
}

bool contains(const Aabb& outer, const Vec3f& p) {
  for (int k = 0; k < 3; ++k)
    if (p[k] < outer.lo[k] || p[k] > outer.hi[k]) return false;
  return true;
}

TEST(Bvh, LeavesHoldEveryTriangleOnceAndBoxesNest) {
  const auto tris = soup(5000, 1);
  const Bvh bvh = build_bvh(tris);
  ASSERT_EQ(bvh.triangles.size(), tris.size());
  std::vector<std::uint32_t> seen(tris.size(), 0);
  for (std::size_t i = 0; i < tris.size(); ++i) {
    ASSERT_LT(bvh.order[i], tris.size());
    ++seen[bvh.order[i]];
    EXPECT_EQ(bvh.triangles[i], tris[bvh.order[i]]);
  }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](std::uint32_t c) { return c == 1; }));
  std::size_t in_leaves = 0;
  for (const BvhNode& n : bvh.nodes) {
    if (n.count > 0) {
      in_leaves += n.count;
      for (std::uint32_t i = n.index; i < n.index + n.count; ++i)
        for (int v = 0; v < 3; ++v) EXPECT_TRUE(contains(n.box, bvh.triangles[i][v]));
    } else {
      for (std::uint32_t c : {n.index, n.index + 1}) {
        EXPECT_TRUE(contains(n.box, bvh.nodes[c].box.lo));
        EXPECT_TRUE(contains(n.box, bvh.nodes[c].box.hi));
      }
    }
  }
  EXPECT_EQ(in_leaves, tris.size());
  // Leaves stay small: about two triangles each on such a soup.
  EXPECT_LT(bvh.nodes.size(), 2 * tris.size());
}

// Each traversal finds the same closest hit as testing every triangle.
TEST(Traversal, AgreesWithBruteForceClosestHit) {
  const auto tris = soup(3000, 2);
  const Bvh bvh = build_bvh(tris);
  Rng r(3);
  for (const char* kname : {"watertight", "moller_trumbore", "plucker"}) {
    const KernelInfo& k = *find_kernel(kname);
    for (TraversalKind kind : kTraversals) {
      int mismatches = 0, hits = 0;
      for (int i = 0; i < 3000; ++i) {
        const Ray ray{Vec3f(float(r.uniform(-15, 15)), float(r.uniform(-15, 15)), float(r.uniform(-15, 15))),
                      Vec3f(float(r.uniform(-1, 1)), float(r.uniform(-1, 1)), float(r.uniform(-1, 1))), 0.0f,
                      INFINITY};
        std::vector<std::optional<KernelHit>> all(bvh.triangles.size());
        KernelStats ks;
        k.impl->intersect(ray, bvh.triangles, all, ks);
        float best = INFINITY;
        for (const auto& h : all)
          if (h && h->t < best) best = h->t;
        TraversalStats ts;
        const auto got = trace(bvh, ray, *k.impl, kind, ks, ts);
        hits += got.has_value();
        const float t = got ? got->hit.t : INFINITY;
        mismatches += t != best;
      }
      EXPECT_EQ(mismatches, 0) << kname << " " << to_string(kind);
      EXPECT_GT(hits, 100) << kname;
    }
  }
}

TEST(Meshes, UvSphereIsClosedAndOutward) {
  const Mesh m = uv_sphere(40000, 1.0, Vec3d(0, 0, 0));
  const auto tris = m.triangles();
  EXPECT_NEAR(double(tris.size()), 40000.0, 40000.0 * 0.02);
  PatchTopology topo;
  analyze_patch(tris, {}, topo);
  EXPECT_TRUE(std::all_of(topo.edge_use.begin(), topo.edge_use.end(), [](int u) { return u == 2; }));
  // Outward: every face normal points away from the centre.
  for (const Triangle& t : tris) {
    const Vec3d a(t[0]), b(t[1]), c(t[2]);
    EXPECT_GT(dot(cross(b - a, c - a), a + b + c), 0.0);
  }
}

SceneRow visibility(const Bvh& bvh, const Vec3f& origin, const char* kernel, TraversalKind kind, std::uint64_t rays) {
  VisibilityConfig cfg;
  cfg.origin = origin;
  cfg.triangles = bvh.order.size();
  cfg.rays = rays;
  cfg.seed = 1;
  cfg.threads = 2;
  const auto tracer = make_bvh_tracer(bvh, *find_kernel(kernel), kind);
  cfg.tracers = {tracer.get()};
  return run_interior_visibility(cfg)[0];
}

// The paper's Table 2 on a small scale: watertight with conservative traversal never
// leaks; world-space Plucker tests leak once the sphere is shifted.
TEST(InteriorVisibility, WatertightConservativeNeverLeaksPluckerLeaksWhenShifted) {
  for (const double shift : {0.0, 1000.0}) {
    const Mesh m = uv_sphere(40000, 1.0, Vec3d(shift, 0, 0));
    const Bvh bvh = build_bvh(m.triangles());
    const Vec3f centre(float(shift), 0.0f, 0.0f);
    const SceneRow wt = visibility(bvh, centre, "watertight", TraversalKind::conservative, 200000);
    EXPECT_EQ(wt.rays, 200000u);
    EXPECT_EQ(wt.leaks, 0u) << "shift " << shift;
    const SceneRow pl = visibility(bvh, centre, "plucker", TraversalKind::standard, 200000);
    if (shift > 0) {
      EXPECT_GT(pl.leaks, 0u);
    }
  }
}

TEST(InteriorVisibility, SameCountsWhateverTheThreadCount) {
  const Mesh m = uv_sphere(20000, 1.0, Vec3d(1000, 0, 0));
  const Bvh bvh = build_bvh(m.triangles());
  VisibilityConfig cfg;
  cfg.origin = Vec3f(1000, 0, 0);
  cfg.triangles = bvh.order.size();
  cfg.rays = 100000;
  const auto a = make_bvh_tracer(bvh, *find_kernel("plucker"), TraversalKind::standard);
  const auto b = make_bvh_tracer(bvh, *find_kernel("watertight"), TraversalKind::ize);
  cfg.tracers = {a.get(), b.get()};
  cfg.threads = 1;
  const auto one = run_interior_visibility(cfg);
  cfg.threads = 3;
  const auto three = run_interior_visibility(cfg);
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].leaks, three[i].leaks);
    EXPECT_EQ(one[i].triangle_tests, three[i].triangle_tests);
  }
}

}  // namespace
}  // namespace wtcheck

namespace wtcheck {
namespace {

// Embree as a peer, over the same triangles: the robust flag does not leak on the
// shifted sphere (the default flags may, depending on the ISA Embree picks).
TEST(EmbreePeer, RobustDoesNotLeakOnTheShiftedSphere) {
  const auto tris = uv_sphere(40000, 1.0, Vec3d(1000, 0, 0)).triangles();
  const auto robust = make_scene_kernel("embree_robust", tris);
  const auto plain = make_scene_kernel("embree", tris);
  VisibilityConfig cfg;
  cfg.origin = Vec3f(1000, 0, 0);
  cfg.triangles = tris.size();
  cfg.rays = 300000;
  cfg.threads = 2;
  cfg.tracers = {robust.get(), plain.get()};
  const auto rows = run_interior_visibility(cfg);
  EXPECT_EQ(rows[0].rays, 300000u);
  EXPECT_EQ(rows[0].leaks, 0u);
  EXPECT_EQ(rows[0].traversal, "embree_robust");
  EXPECT_FALSE(rows[0].counted);
  EXPECT_EQ(rows[1].rays, 300000u);
  // A ray that certainly hits: straight out along +x from the centre.
  TraversalStats ts;
  KernelStats ks;
  const auto h = robust->trace(Ray{Vec3f(1000, 0, 0), Vec3f(1, 0, 0), 0.0f, INFINITY}, ts, ks);
  ASSERT_TRUE(h.has_value());
  EXPECT_NEAR(h->t, 1.0f, 1e-3f);
}

}  // namespace
}  // namespace wtcheck


namespace wtcheck {
namespace {

TEST(MeshPremise, ClosedSpherePassesOpenAndInconsistentMeshesFail) {
  Mesh sphere = uv_sphere(2000, 1.0, Vec3d(0, 0, 0));
  EXPECT_TRUE(check_closed_mesh(sphere).ok) << check_closed_mesh(sphere).problem;
  Mesh open = sphere;
  open.faces.pop_back();
  const PremiseReport o = check_closed_mesh(open);
  EXPECT_FALSE(o.ok);
  EXPECT_FALSE(o.closed);
  Mesh flipped = sphere;
  std::swap(flipped.faces[0][1], flipped.faces[0][2]);
  EXPECT_FALSE(check_closed_mesh(flipped).manifold_oriented);
}

TEST(MeshFiles, ReadsOffWeldsVerticesAndRefusesBadFiles) {
  const auto dir = std::filesystem::temp_directory_path() / "wtcheck_test_mesh_files";
  std::filesystem::create_directories(dir);
  // A tetrahedron written with every face's vertices repeated: welding by float bits
  // must give back 4 vertices and a closed mesh.
  {
    std::ofstream f(dir / "tet.off");
    f << "OFF\n12 4 0\n";
    const char* v[4] = {"1 1 1", "1 -1 -1", "-1 1 -1", "-1 -1 1"};
    const int faces[4][3] = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
    for (const auto& fc : faces)
      for (int k : fc) f << v[k] << "\n";
    for (int i = 0; i < 4; ++i) f << "3 " << 3 * i << " " << 3 * i + 1 << " " << 3 * i + 2 << "\n";
  }
  const MeshFileResult r = read_mesh_file(dir / "tet.off");
  ASSERT_TRUE(r.mesh.has_value()) << r.error;
  EXPECT_EQ(r.mesh->vertices.size(), 4u);
  EXPECT_EQ(r.mesh->faces.size(), 4u);
  EXPECT_TRUE(check_closed_mesh(*r.mesh).ok) << check_closed_mesh(*r.mesh).problem;
  EXPECT_FALSE(read_mesh_file(dir / "missing.obj").mesh.has_value());
  { std::ofstream(dir / "junk.off") << "this is not a mesh\n"; }
  EXPECT_FALSE(read_mesh_file(dir / "junk.off").mesh.has_value());
  const MeshFileResult capped = read_mesh_file(dir / "tet.off", 3);
  EXPECT_FALSE(capped.mesh.has_value());
  EXPECT_NE(capped.error.find("too many faces"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace wtcheck
