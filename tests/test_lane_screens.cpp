// The kernels' lane screens change no answer: intersect_batch with columns gives what
// intersect gives on the list, bit for bit, for every kernel, on cases of every generator,
// on adversarial cases and special values, and on the column views the metamorphic
// relations run on. The screens must also reject triangles (else the equality says
// nothing), and a wrong batch answer must be caught by the same comparison.
#include <gtest/gtest.h>

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "adversarial_cases.h"
#include "forwarding_kernel.h"
#include "generators/generator.h"
#include "generators/rng.h"
#include "geometry/triangle_columns.h"
#include "judge/judge.h"
#include "kernels/registry.h"

namespace wtcheck {
namespace {

struct Comparison {
  std::size_t pairs = 0, mismatches = 0;
  std::uint64_t screened = 0, fallbacks = 0;
  std::string first;
};

std::uint32_t bits(float x) { return std::bit_cast<std::uint32_t>(x); }

// The same bits, or both NaN: which operand's payload a NaN carries is up to the compiler
// (it may swap the operands of a sum or a product), so two compilations of one kernel can
// differ there.
bool same(float a, float b) { return bits(a) == bits(b) || (std::isnan(a) && std::isnan(b)); }
bool same(const std::optional<KernelHit>& a, const std::optional<KernelHit>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  return same(a->t, b->t) && same(a->u, b->u) && same(a->v, b->v) && same(a->w, b->w);
}

// A pair in hex floats, to make it a case file by hand.
std::string describe(const Ray& r, const Triangle& t, bool list_hit, bool batch_hit) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "ray (%a %a %a) dir (%a %a %a), triangle (%a %a %a) (%a %a %a) (%a %a %a): list %s, batch %s",
                r.org[0], r.org[1], r.org[2], r.dir[0], r.dir[1], r.dir[2], t[0][0], t[0][1], t[0][2], t[1][0], t[1][1],
                t[1][2], t[2][0], t[2][1], t[2][2], list_hit ? "hit" : "miss", batch_hit ? "hit" : "miss");
  return buf;
}

// Kernel `k` on `tris` as a list and as a batch with `columns`; every difference counts,
// the fallback counts included.
void compare(const Kernel& k, const Ray& ray, std::span<const Triangle> tris, const TriangleColumns& columns,
             Comparison& out) {
  std::vector<std::optional<KernelHit>> list(tris.size()), batch(tris.size(), KernelHit{});
  KernelStats list_stats, batch_stats;
  k.intersect(ray, tris, list, list_stats);
  k.intersect_batch(ray, {tris, &columns}, batch, batch_stats);
  out.pairs += tris.size();
  out.screened += batch_stats.screened;
  out.fallbacks += list_stats.fallbacks;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    if (same(list[i], batch[i])) continue;
    if (out.mismatches++ == 0) out.first = describe(ray, tris[i], list[i].has_value(), batch[i].has_value());
  }
  if (list_stats.fallbacks != batch_stats.fallbacks && out.mismatches++ == 0) out.first = "fallback count";
}

Vec3f relabel(const Vec3f& v) { return Vec3f(v[2], v[0], v[1]); }

// The case and the transformed copies the metamorphic relations make, each against the
// column view that stands for it.
void compare_case(const Kernel& k, const Case& c, Comparison& out) {
  TriangleColumnStore store;
  store.assign(c.triangles);
  const TriangleColumns& cols = store.columns();
  std::vector<Triangle> cyclic, winding, relabelled;
  for (const Triangle& t : c.triangles) {
    cyclic.push_back(Triangle{{t[1], t[2], t[0]}});
    winding.push_back(Triangle{{t[0], t[2], t[1]}});
    relabelled.push_back(Triangle{{relabel(t[0]), relabel(t[1]), relabel(t[2])}});
  }
  Ray relabelled_ray = c.ray;
  relabelled_ray.org = relabel(c.ray.org);
  relabelled_ray.dir = relabel(c.ray.dir);
  compare(k, c.ray, c.triangles, cols, out);
  compare(k, c.ray, cyclic, cols.with_vertices(1, 2, 0), out);
  compare(k, c.ray, winding, cols.with_vertices(0, 2, 1), out);
  compare(k, relabelled_ray, relabelled, cols.with_axes(2, 0, 1), out);
}

// A value from the edges of float: zeros of both signs, subnormals, the largest floats,
// infinities, NaN, small integers (exact edge and vertex hits) and plain values.
float special(Rng& r) {
  constexpr float kValues[] = {0.0f, -0.0f, 0x1p-149f, -0x1p-149f, 0x1p-126f, FLT_MAX, -FLT_MAX,
                               INFINITY, -INFINITY, NAN, 1.0f, -1.0f, 2.0f, 0.5f};
  const int pick = int(r.integer(0, 27));
  if (pick < 14) return kValues[pick];
  if (pick < 21) return float(r.integer(-3, 3));
  return float(r.uniform(-4, 4));
}

std::vector<Case> cases() {
  std::vector<Case> out;
  // Every generator's own cases; the one-triangle ones merged eight at a time under the
  // first one's ray, so that their triangles fill lanes too.
  for (const GeneratorInfo& g : all_generators()) {
    Case merged;
    for (std::uint64_t i = 0; i < 160; ++i) {
      Case c = g.make(17, i);
      if (merged.triangles.empty()) merged.ray = c.ray;
      merged.triangles.insert(merged.triangles.end(), c.triangles.begin(), c.triangles.end());
      if (i % 8 == 7) out.push_back(std::move(merged)), merged = Case{};
      out.push_back(std::move(c));
    }
  }
  // Adversarial cases, merged the same way.
  for (std::uint64_t i = 0; i < 2000; i += 8) {
    Case merged = testing::adversarial_case(5, i);
    for (std::uint64_t j = 1; j < 8; ++j) {
      const Case c = testing::adversarial_case(5, i + j);
      merged.triangles.insert(merged.triangles.end(), c.triangles.begin(), c.triangles.end());
    }
    out.push_back(std::move(merged));
  }
  // Special values in rays and triangles.
  Rng r(99);
  for (int i = 0; i < 400; ++i) {
    Case c;
    c.ray.org = Vec3f(special(r), special(r), special(r));
    c.ray.dir = Vec3f(special(r), special(r), special(r));
    // Ranges: the default, a finite one, an empty one, and special values at either end.
    if (i % 5 == 1) c.ray.tnear = 0.5f, c.ray.tfar = 4.0f;
    if (i % 5 == 2) c.ray.tnear = 4.0f, c.ray.tfar = 0.5f;
    if (i % 5 == 3) c.ray.tnear = special(r), c.ray.tfar = special(r);
    const int n = int(r.integer(4, 23));
    for (int t = 0; t < n; ++t) {
      Triangle tri;
      for (int v = 0; v < 3; ++v) tri[v] = Vec3f(special(r), special(r), special(r));
      c.triangles.push_back(tri);
    }
    out.push_back(std::move(c));
  }
  return out;
}

const std::vector<Case>& test_cases() {
  static const std::vector<Case> all = cases();
  return all;
}

TEST(LaneScreens, BatchAnswersAreTheListAnswers) {
  for (const KernelInfo& k : all_kernels()) {
    Comparison cmp;
    for (const Case& c : test_cases()) compare_case(*k.impl, c, cmp);
    EXPECT_EQ(cmp.mismatches, 0u) << k.name << ": first at " << cmp.first;
    EXPECT_GT(cmp.pairs, 100000u) << k.name;
    // The fallback counts compared are not all zero.
    if (k.name == "watertight") {
      EXPECT_GT(cmp.fallbacks, 1000u);
    }
  }
}

// A kernel without a batch path of its own: intersect_batch is the per-triangle path.
using ListOnly = testing::ForwardingKernel;

// What a case file may hold (and so what the oracle takes): finite points and directions,
// 0 <= tnear < tfar, tfar possibly infinite.
bool judgeable(const Case& c) {
  bool ok = all_finite(c.ray.org) && all_finite(c.ray.dir) && c.ray.tnear >= 0.0f && c.ray.tfar > c.ray.tnear &&
            std::isfinite(c.ray.tnear);
  for (const Triangle& t : c.triangles) ok = ok && all_finite(t[0]) && all_finite(t[1]) && all_finite(t[2]);
  return ok;
}

TEST(LaneScreens, TheJudgeCountsTheSameThroughEitherPath) {
  // Through the judge, whose relations run on the column views it makes itself: every
  // count, failure kind and relation the same as with the per-triangle path alone.
  std::vector<const Case*> cases;
  for (const Case& c : test_cases())
    if (judgeable(c)) cases.push_back(&c);
  ASSERT_GT(cases.size(), 2000u);
  for (const KernelInfo& k : all_kernels()) {
    const ListOnly list_only(*k.impl);
    KernelInfo plain = k;
    plain.impl = &list_only;
    Counts batch_counts, list_counts;
    std::size_t differing_cases = 0;
    for (const Case* cp : cases) {
      const Case& c = *cp;
      oracle::Stats stats;
      CaseFacts facts;
      facts.establish(c, stats);
      Judge judge;
      const Judgement a = judge.run(k, c, facts);
      const Judgement b = judge.run(plain, c, facts);
      batch_counts += a.counts;
      list_counts += b.counts;
      differing_cases += a.failures != b.failures || a.metamorphic.violated != b.metamorphic.violated ||
                         a.metamorphic.outside_band != b.metamorphic.outside_band;
    }
    EXPECT_EQ(differing_cases, 0u) << k.name;
    EXPECT_TRUE(batch_counts == list_counts) << k.name;
    EXPECT_GT(batch_counts.metamorphic_violations, 0u) << k.name << ": the relations compared are not all quiet";
  }
}

TEST(LaneScreens, EveryBuiltInKernelScreens) {
  // Each screen rejects most triangles of these cases but not all: the batch path's
  // shortcut and its per-triangle test both run.
  for (const char* name : {"watertight", "watertight_cull", "watertight_nofallback", "watertight_widefallback",
                           "watertight_single", "watertight_single_cull", "moller_trumbore",
                           "moller_trumbore_double", "plucker"}) {
    const KernelInfo* k = find_kernel(name);
    ASSERT_NE(k, nullptr) << name;
    Comparison cmp;
    for (const Case& c : test_cases()) compare_case(*k->impl, c, cmp);
    EXPECT_GT(cmp.screened, cmp.pairs / 2) << name;
    EXPECT_LT(cmp.screened, cmp.pairs) << name;
  }
}

TEST(LaneScreens, ColumnViewsAreTheTransformedTriangles) {
  const Case& c = test_cases().at(7);  // the first generator's first eight cases, merged
  ASSERT_GE(c.triangles.size(), 8u);
  TriangleColumnStore store;
  store.assign(c.triangles);
  const TriangleColumns cyclic = store.columns().with_vertices(1, 2, 0);
  const TriangleColumns winding = store.columns().with_vertices(0, 2, 1);
  const TriangleColumns relabelled = store.columns().with_axes(2, 0, 1);
  constexpr int kReversed[3] = {0, 2, 1};
  for (std::size_t i = 0; i < c.triangles.size(); ++i)
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(bits(cyclic.c[v][k][i]), bits(c.triangles[i][(v + 1) % 3][k]));
        EXPECT_EQ(bits(winding.c[v][k][i]), bits(c.triangles[i][kReversed[v]][k]));
        EXPECT_EQ(bits(relabelled.c[v][k][i]), bits(relabel(c.triangles[i][v])[k]));
      }
}

// A kernel whose batch answers differ from its list answers in one way.
class WrongBatch final : public testing::ForwardingKernel {
 public:
  enum class Fault { drop_a_hit, move_t, count_a_fallback };
  WrongBatch(const Kernel& inner, Fault fault) : ForwardingKernel(inner), fault_(fault) {}
  void intersect_batch(const Ray& ray, const TriangleBatch& b, std::span<std::optional<KernelHit>> out,
                       KernelStats& stats) const override {
    inner().intersect_batch(ray, b, out, stats);
    for (std::optional<KernelHit>& h : out) {
      if (!h) continue;
      if (fault_ == Fault::drop_a_hit) h.reset();
      if (fault_ == Fault::move_t) h->t = std::nextafter(h->t, INFINITY);
      if (fault_ == Fault::count_a_fallback) ++stats.fallbacks;
      break;
    }
  }

 private:
  Fault fault_;
};

TEST(LaneScreens, AWrongBatchAnswerIsCaught) {
  const KernelInfo* k = find_kernel("watertight");
  ASSERT_NE(k, nullptr);
  for (const WrongBatch::Fault f :
       {WrongBatch::Fault::drop_a_hit, WrongBatch::Fault::move_t, WrongBatch::Fault::count_a_fallback}) {
    const WrongBatch wrong(*k->impl, f);
    Comparison cmp;
    for (const Case& c : test_cases()) compare_case(wrong, c, cmp);
    EXPECT_GT(cmp.mismatches, 0u) << int(f);
  }
}

}  // namespace
}  // namespace wtcheck
