// The positive control every ray caster under test gets before its counts mean anything:
// on rays the oracle says must hit one triangle robustly (from the centre of a closed sphere
// through each triangle's centroid) it reports that triangle at the right t, on rays that
// must miss robustly (pointing away from the sphere) it reports nothing, and on the same
// sphere with one triangle removed (the closed-mesh premise bypassed for this control only)
// it reports the leaks through the hole. That proves the plumbing (indices, t, units) of the
// adapters, the built-in Embree peers and the example tracers alike.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "adapters/adapters.h"
#include "bvh/bvh.h"
#include "campaign/campaign.h"
#include "kernels/command_kernel.h"
#ifdef WTCHECK_HAVE_THREEJS_ADAPTER
#include "adapters/threejs.h"
#endif
#include "geometry/float_bits.h"
#include "oracle/oracle.h"
#include "scene/abi_tracer.h"
#include "scene/effects.h"
#include "scene/meshes.h"

namespace wtcheck {
namespace {

using MakeTracer = std::function<std::unique_ptr<SceneTracer>(const IndexedMesh&)>;

struct Subject {
  std::string name;
  MakeTracer make;
};

// The adapters, the scene kernels, two example tracers and the example peer.
std::size_t subject_count() { return adapters().size() + std::size(kSceneKernels) + 3; }

std::vector<Subject> subjects() {
  std::vector<Subject> s;
  for (const AdapterInfo& a : adapters()) s.push_back({a.name, a.make});
  for (const char* k : kSceneKernels)
    s.push_back({k, [k](const IndexedMesh& m) { return make_scene_kernel(k, m.triangles()); }});
  for (const char* path : {WTCHECK_EMBREE_TRACER, WTCHECK_BRUTEFORCE_TRACER}) {
    const TracerPlugin* p = nullptr;
    for (const TracerPlugin* q : tracer_plugins())
      if (q->path == path) p = q;
    if (!p) p = &load_tracer_plugin(path);
    s.push_back({p->name, [p](const IndexedMesh& m) { return make_user_tracer(*p, m); }});
  }
  static const TracerPlugin& peer = register_command_tracer(std::string("control_peer=") + WTCHECK_PEER, 30);
  s.push_back({peer.name, [](const IndexedMesh& m) { return make_user_tracer(peer, m); }});
  return s;
}

Vec3f centroid(const Triangle& t) {
  Vec3f c;
  for (int k = 0; k < 3; ++k) c[k] = float((double(t[0][k]) + double(t[1][k]) + double(t[2][k])) / 3.0);
  return c;
}

class AdapterControl : public ::testing::TestWithParam<std::size_t> {};

TEST_P(AdapterControl, HitsWhatMustBeHitMissesWhatMustBeMissedAndLeaksThroughAHole) {
  static const std::vector<Subject> all = subjects();
  ASSERT_EQ(all.size(), subject_count());
  const Subject& subject = all.at(GetParam());
  SCOPED_TRACE(subject.name);
  const Vec3d centre(3, -2, 1);
  const IndexedMesh mesh = uv_sphere(200, 1.0, centre);
  const std::vector<Triangle> tris = mesh.triangles();
  const auto tracer = subject.make(mesh);
  const Vec3f o{float(centre[0]), float(centre[1]), float(centre[2])};
  oracle::Stats st;
  TraversalStats ts;
  KernelStats ks;
  std::size_t robust = 0;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    const Vec3f c = centroid(tris[i]);
    const Ray ray{o, Vec3f(c[0] - o[0], c[1] - o[1], c[2] - o[2]), 0.0f, INFINITY};
    // The oracle: triangle i is hit robustly, and no other triangle is hit at all.
    const oracle::PairResult r = oracle::classify(ray, tris[i], st);
    ASSERT_EQ(r.category, oracle::Category::interior);
    ASSERT_FALSE(r.in_band);
    for (std::size_t j = 0; j < tris.size(); ++j) {
      if (j == i) continue;
      ASSERT_FALSE(oracle::is_hit(oracle::classify(ray, tris[j], st).category)) << i << " " << j;
    }
    ++robust;
    const auto h = tracer->trace(ray, ts, ks);
    ASSERT_TRUE(h.has_value()) << "ray " << i;
    EXPECT_EQ(h->triangle, i);
    EXPECT_LE(ulps_between(h->t, r.t), 64u) << h->t << " vs " << r.t;
    // Pointing away from the sphere from outside it: must miss.
    const Ray away{Vec3f(c[0] + 2 * (c[0] - o[0]), c[1] + 2 * (c[1] - o[1]), c[2] + 2 * (c[2] - o[2])), ray.dir, 0.0f,
                   INFINITY};
    for (const Triangle& t : tris) ASSERT_FALSE(oracle::is_hit(oracle::classify(away, t, st).category));
    EXPECT_FALSE(tracer->trace(away, ts, ks).has_value()) << "ray " << i;
  }
  EXPECT_EQ(robust, tris.size());

  // One triangle removed: the ray through its centroid leaks, and so do random interior rays.
  IndexedMesh holed = mesh;
  const std::size_t gone = tris.size() / 3;
  holed.faces.erase(holed.faces.begin() + std::ptrdiff_t(gone));
  const auto leaky = subject.make(holed);
  const Vec3f c = centroid(tris[gone]);
  EXPECT_FALSE(leaky->trace(Ray{o, Vec3f(c[0] - o[0], c[1] - o[1], c[2] - o[2]), 0.0f, INFINITY}, ts, ks).has_value());
  const Bvh bvh = build_bvh(holed.triangles());
  EffectConfig cfg;
  cfg.kind = EffectKind::interior_visibility;
  cfg.bvh = &bvh;
  cfg.origins = {o};
  cfg.rays = 20000;
  cfg.tracers = {leaky.get()};
  const EffectResult res = run_effect(cfg);
  EXPECT_GT(res.rows[0].leaks, 0u);
  EXPECT_EQ(res.rows[0].invalid_hits, 0u);
}

// All hits, for every ray caster that can list them: a ray from outside through a
// triangle's centroid and the sphere's centre crosses the sphere twice; wherever the oracle
// says every hit is robust (and every other triangle a robust miss), all_hits lists exactly
// the oracle's hit triangles, each once, at the right t. A ray pointing away lists nothing,
// and with one triangle removed the ray through the hole lists one hit fewer.
void all_hits_control(const std::string& name, const MakeTracer& make) {
  SCOPED_TRACE(name);
  const Vec3d centre(3, -2, 1);
  const IndexedMesh mesh = uv_sphere(200, 1.0, centre);
  const std::vector<Triangle> tris = mesh.triangles();
  const auto tracer = make(mesh);
  const Vec3f o{float(centre[0]), float(centre[1]), float(centre[2])};
  oracle::Stats st;
  std::vector<TraceResult> hits;
  std::size_t judged = 0;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    const Vec3f c = centroid(tris[i]);
    const Vec3f d(o[0] - c[0], o[1] - c[1], o[2] - c[2]);
    const Ray ray{Vec3f(c[0] - 2 * d[0], c[1] - 2 * d[1], c[2] - 2 * d[2]), d, 0.0f, INFINITY};
    std::vector<std::pair<std::uint32_t, float>> expected;
    bool robust = true;
    for (std::size_t j = 0; j < tris.size(); ++j) {
      const oracle::PairResult r = oracle::classify(ray, tris[j], st);
      robust = robust && (oracle::is_hit(r.category) ? r.category == oracle::Category::interior && !r.in_band : !r.in_band);
      if (oracle::is_hit(r.category)) expected.emplace_back(std::uint32_t(j), r.t);
    }
    if (!robust) continue;
    ++judged;
    ASSERT_EQ(expected.size(), 2u) << "ray " << i;
    ASSERT_TRUE(tracer->all_hits(ray, hits));
    std::sort(hits.begin(), hits.end(), [](const TraceResult& a, const TraceResult& b) { return a.triangle < b.triangle; });
    ASSERT_EQ(hits.size(), expected.size()) << "ray " << i;
    for (std::size_t k = 0; k < hits.size(); ++k) {
      EXPECT_EQ(hits[k].triangle, expected[k].first) << "ray " << i;
      EXPECT_LE(ulps_between(hits[k].t, expected[k].second), 64u) << hits[k].t << " vs " << expected[k].second;
    }
    const Ray away{Vec3f(c[0] - 3 * d[0], c[1] - 3 * d[1], c[2] - 3 * d[2]), Vec3f(-d[0], -d[1], -d[2]), 0.0f, INFINITY};
    ASSERT_TRUE(tracer->all_hits(away, hits));
    EXPECT_TRUE(hits.empty()) << "ray " << i;
  }
  EXPECT_GT(judged, tris.size() / 2);
  IndexedMesh holed = mesh;
  const std::size_t gone = tris.size() / 3;
  holed.faces.erase(holed.faces.begin() + std::ptrdiff_t(gone));
  const auto leaky = make(holed);
  const Vec3f c = centroid(tris[gone]);
  const Vec3f d(o[0] - c[0], o[1] - c[1], o[2] - c[2]);
  ASSERT_TRUE(leaky->all_hits(Ray{Vec3f(c[0] - 2 * d[0], c[1] - 2 * d[1], c[2] - 2 * d[2]), d, 0.0f, INFINITY}, hits));
  EXPECT_EQ(hits.size(), 1u);
}

// Ray casters without all_hits: the process protocol has no all-hits message, and the
// Embree example tracer leaves the ABI's all_hits NULL.
bool lists_no_hits(const std::string& name) {
  return name == "threejs" || name == "tracer:control_peer" || name == "tracer:embree_robust_example";
}

TEST_P(AdapterControl, AllHitsListsEveryRobustHitOnce) {
  static const std::vector<Subject> all = subjects();
  const Subject& subject = all.at(GetParam());
  std::vector<TraceResult> hits;
  const IndexedMesh mesh = uv_sphere(200, 1.0, Vec3d(3, -2, 1));
  const bool can = subject.make(mesh)->all_hits(Ray{Vec3f(3, -2, 1), Vec3f(1, 0, 0), 0.0f, INFINITY}, hits);
  EXPECT_EQ(can, !lists_no_hits(subject.name)) << subject.name;
  if (!can) GTEST_SKIP() << subject.name << " cannot list all hits";
  all_hits_control(subject.name, subject.make);
}

// A ray from outside through the sphere's centre, with tnear past the near crossing: every
// ray caster must report the far crossing (a query that starts at the origin and drops its
// first hit for being before tnear reports nothing).
TEST_P(AdapterControl, ARangeStartingPastTheNearSurfaceHitsTheFarOne) {
  static const std::vector<Subject> all = subjects();
  const Subject& subject = all.at(GetParam());
  SCOPED_TRACE(subject.name);
  const IndexedMesh mesh = uv_sphere(200, 1.0, Vec3d(3, -2, 1));
  const auto tracer = subject.make(mesh);
  TraversalStats ts;
  KernelStats ks;
  // From x = 0 along +x through the centre: the sphere spans x in [2, 4].
  const Ray near_only{Vec3f(0.0f, -2.0f, 1.0f), Vec3f(1, 0, 0), 0.0f, INFINITY};
  const auto first = tracer->trace(near_only, ts, ks);
  ASSERT_TRUE(first);
  EXPECT_LT(first->t, 2.5f);
  Ray past = near_only;
  past.tnear = 3.0f;
  const auto far = tracer->trace(past, ts, ks);
  ASSERT_TRUE(far) << "the far side was hidden by the near one";
  EXPECT_GT(far->t, 3.5f);
  EXPECT_LE(far->t, 4.0f);  // the ray meets the equator vertex at x = 4
}

TEST(BvhTracerControl, AllHitsListsEveryRobustHitOnce) {
  for (TraversalKind t : kTraversals)
    all_hits_control(std::string("watertight+") + std::string(to_string(t)), [t](const IndexedMesh& m) {
      struct Owned : SceneTracer {  // the BVH lives as long as its tracer
        Bvh bvh;
        std::unique_ptr<SceneTracer> inner;
        std::string kernel() const override { return inner->kernel(); }
        std::string traversal() const override { return inner->traversal(); }
        std::optional<TraceResult> trace(const Ray& r, TraversalStats& ts, KernelStats& ks) const override {
          return inner->trace(r, ts, ks);
        }
        bool all_hits(const Ray& r, std::vector<TraceResult>& out) const override { return inner->all_hits(r, out); }
      };
      auto o = std::make_unique<Owned>();
      o->bvh = build_bvh(m.triangles());
      o->inner = make_bvh_tracer(o->bvh, *find_kernel("watertight"), t);
      return std::unique_ptr<SceneTracer>(std::move(o));
    });
}

INSTANTIATE_TEST_SUITE_P(All, AdapterControl, ::testing::Range<std::size_t>(0, subject_count()));

}  // namespace
}  // namespace wtcheck

#ifdef WTCHECK_HAVE_THREEJS_ADAPTER
namespace wtcheck {
namespace {

// three.js pair by pair (Ray.intersectTriangle, in double): on `random`, where almost every
// pair is robust, it answers every robust hit and every robust miss as the oracle does.
TEST(ThreejsRay, AnswersRobustPairsAsTheOracleDoes) {
  CampaignConfig cfg;
  cfg.kernels = {&register_named_command_kernel(kThreejsRayKernel, *threejs_command(), 30)};
  cfg.generators = {find_generator("random")};
  cfg.cases = 3000;
  cfg.threads = 2;
  const CampaignResult r = run_campaign(cfg, {});
  const Counts& c = r.rows.at(0).counts;
  EXPECT_EQ(c.pairs, 3000u);
  EXPECT_EQ(c.false_negatives, 0u);
  EXPECT_EQ(c.false_positives, 0u);
  EXPECT_EQ(c.nonfinite_results, 0u);
  // Hits were reported (the oracle's interior pairs), not only misses.
  EXPECT_GT(r.generators.at(0).categories[int(oracle::Category::interior)], 100u);
}

}  // namespace
}  // namespace wtcheck
#endif
