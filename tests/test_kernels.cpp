// Each kernel on textbook cases, plus the behaviours the papers predict.
#include <gtest/gtest.h>

#include <bit>
#include <cfloat>
#include <cmath>
#include <utility>

#include "generators/rng.h"
#include "geometry/shear_axes.h"
#include "kernels/plucker.h"
#include "kernels/registry.h"
#include "oracle/oracle.h"

namespace wtcheck {
namespace {

const Triangle kTri{{Vec3f(0, 0, 0), Vec3f(1, 0, 0), Vec3f(0, 1, 0)}};

std::optional<KernelHit> run(const KernelInfo& k, const Ray& r, const Triangle& t,
                             KernelStats* stats = nullptr) {
  KernelStats local;
  std::optional<KernelHit> out[1];
  k.impl->intersect(r, std::span<const Triangle>(&t, 1), out, stats ? *stats : local);
  return out[0];
}

Ray ray(Vec3f o, Vec3f d, float tnear = 0.0f, float tfar = INFINITY) { return Ray{o, d, tnear, tfar}; }

TEST(Kernels, RegistryHasTheBuiltInKernels) {
  for (const char* n : {"watertight", "watertight_cull", "watertight_nofallback", "moller_trumbore",
                        "moller_trumbore_double", "plucker"}) {
    const KernelInfo* k = find_kernel(n);
    ASSERT_NE(k, nullptr) << n;
    EXPECT_FALSE(k->description.empty());
    EXPECT_FALSE(k->citation.empty());
  }
  EXPECT_TRUE(find_kernel("watertight_cull")->culls_backfaces);
  EXPECT_FALSE(find_kernel("watertight")->culls_backfaces);
  EXPECT_EQ(find_kernel("nosuch"), nullptr);
}

TEST(Kernels, TextbookHitWithBarycentrics) {
  // Hit point (0.25, 0.5, 0) = (1-u-v) a + u b + v c with u = 0.25, v = 0.5; t = 2.
  for (const KernelInfo& k : all_kernels()) {
    const Ray down = ray({0.25f, 0.5f, 2}, {0, 0, -1});
    const auto h = run(k, down, kTri);
    ASSERT_TRUE(h) << k.name;
    EXPECT_FLOAT_EQ(h->t, 2.0f) << k.name;
    EXPECT_FLOAT_EQ(h->u, 0.25f) << k.name;
    EXPECT_FLOAT_EQ(h->v, 0.5f) << k.name;
    // From below the triangle is a back face.
    const auto back = run(k, ray({0.25f, 0.5f, -2}, {0, 0, 1}), kTri);
    EXPECT_EQ(back.has_value(), !k.culls_backfaces) << k.name;
  }
}

TEST(Kernels, TextbookMisses) {
  const Vec3f down(0, 0, -1);
  for (const KernelInfo& k : all_kernels()) {
    EXPECT_FALSE(run(k, ray({2, 2, 1}, down), kTri)) << k.name << " outside";
    EXPECT_FALSE(run(k, ray({0.6f, 0.6f, 1}, down), kTri)) << k.name << " beyond hypotenuse";
    EXPECT_FALSE(run(k, ray({0.25f, 0.25f, -1}, down), kTri)) << k.name << " behind origin";
    EXPECT_FALSE(run(k, ray({0.25f, 0.25f, 1}, down, 0.0f, 0.5f), kTri)) << k.name << " beyond tfar";
    EXPECT_FALSE(run(k, ray({0.25f, 0.25f, 1}, down, 1.5f, 3.0f), kTri)) << k.name << " before tnear";
    EXPECT_FALSE(run(k, ray({0.25f, 0.25f, 1}, {1, 0, 0}), kTri)) << k.name << " parallel";
    const Triangle collinear{{Vec3f(0, 0, 0), Vec3f(1, 1, 0), Vec3f(2, 2, 0)}};
    EXPECT_FALSE(run(k, ray({1, 1, 1}, down), collinear)) << k.name << " degenerate";
    const Triangle point{{Vec3f(1, 1, 0), Vec3f(1, 1, 0), Vec3f(1, 1, 0)}};
    EXPECT_FALSE(run(k, ray({1, 1, 1}, down), point)) << k.name << " point";
  }
}

TEST(Kernels, WatertightCountsZeroEdgesAsInsideAndFallsBack) {
  const KernelInfo& wt = *find_kernel("watertight");
  KernelStats st;
  // Exactly on the edge y = 0: U, V or W is exactly 0 in float.
  EXPECT_TRUE(run(wt, ray({0.5f, 0, 1}, {0, 0, -1}), kTri, &st));
  EXPECT_EQ(st.fallbacks, 1u);
  EXPECT_TRUE(run(wt, ray({0, 0, 1}, {0, 0, -1}), kTri, &st));  // vertex
  EXPECT_EQ(st.fallbacks, 2u);
  EXPECT_TRUE(run(wt, ray({0.25f, 0.25f, 1}, {0, 0, -1}), kTri, &st));
  EXPECT_EQ(st.fallbacks, 2u);  // no fallback for a clear interior hit
}

TEST(Kernels, MollerTrumboreRejectsSmallDeterminantsAsPublished) {
  // det = e1 . (d x e2) ~ 1e-8 < 1e-6 for a triangle of size 1e-4 and |d| = 1.
  const float s = 1e-4f;
  const Triangle small{{Vec3f(0, 0, 0), Vec3f(s, 0, 0), Vec3f(0, s, 0)}};
  const Ray r = ray({s / 4, s / 4, 1}, {0, 0, -1});
  oracle::Stats os;
  ASSERT_EQ(oracle::classify(r, small, os).category, oracle::Category::interior);
  EXPECT_FALSE(run(*find_kernel("moller_trumbore"), r, small));
  EXPECT_FALSE(run(*find_kernel("moller_trumbore_double"), r, small));
  EXPECT_TRUE(run(*find_kernel("watertight"), r, small));
}

TEST(Kernels, PluckerEdgeTestIsAntiCommutative) {
  Rng rng(5);
  for (int i = 0; i < 100000; ++i) {
    auto pt = [&] {
      return Vec3f(float(rng.uniform(-1e3, 1e3)), float(rng.uniform(-1e3, 1e3)), float(rng.uniform(-1e3, 1e3)));
    };
    const Ray r = ray(pt(), pt());
    const auto pr = Plucker<float>::prepare(r);
    const Vec3f p = pt(), q = pt();
    const float a = plucker_side(pr.dir, pr.moment, p, q), b = plucker_side(pr.dir, pr.moment, q, p);
    ASSERT_EQ(std::bit_cast<std::uint32_t>(a), std::bit_cast<std::uint32_t>(-b));
  }
}

// Section 3.2: without the fallback, tiny triangles missed at a large distance can
// report hits because both products of an edge round to the same float; with the
// fallback they cannot.
TEST(Kernels, NoFallbackGivesFalsePositivesOnTinyFarTrianglesAndFallbackDoesNot) {
  const KernelInfo& nofb = *find_kernel("watertight_nofallback");
  const KernelInfo& wt = *find_kernel("watertight");
  Rng rng(9);
  int nofb_fp = 0, wt_fp = 0;
  oracle::Stats os;
  for (int i = 0; i < 20000; ++i) {
    // A triangle of size 1e-6..1e-4 around (1e4, y, z), |y|, |z| in [1, 100], the ray
    // along +x from the origin: it misses by 1 to 100 units, 1e4 units away.
    const Vec3f c(1e4f, float(rng.uniform(1, 100)), float(rng.uniform(1, 100)));
    const double size = std::pow(10.0, rng.uniform(-6, -4));
    Triangle t;
    for (int v = 0; v < 3; ++v)
      t[v] = c + Vec3f(0.0f, float(rng.uniform(-size, size)), float(rng.uniform(-size, size)));
    const Ray r = ray({0, 0, 0}, {1, 0, 0});
    const auto o = oracle::classify(r, t, os);
    const bool robust_miss = !oracle::is_hit(o.category) && !o.in_band;
    nofb_fp += robust_miss && run(nofb, r, t).has_value();
    wt_fp += robust_miss && run(wt, r, t).has_value();
  }
  EXPECT_GT(nofb_fp, 0);
  EXPECT_EQ(wt_fp, 0);
}

// The shear axes follow Appendix A's rule, written here as the plain comparisons: kz is the
// first axis of largest |dir|, kx and ky the next two cyclically, swapped when dir[kz] < 0.
// Every direction whose components are drawn from ties, both zeros, subnormals, the
// largest float, an infinity and NaN.
TEST(Kernels, ShearAxesFollowTheRuleOnEveryKindOfComponent) {
  const float values[] = {0.0f, -0.0f, 1.0f, -1.0f, 2.0f, -2.0f, 0x1p-149f, -0x1p-149f, FLT_MAX, -FLT_MAX,
                          INFINITY, -INFINITY, NAN};
  int checked = 0;
  for (float x : values)
    for (float y : values)
      for (float z : values) {
        const Vec3f d(x, y, z);
        int kz = 0;
        if (std::fabs(d[1]) > std::fabs(d[kz])) kz = 1;
        if (std::fabs(d[2]) > std::fabs(d[kz])) kz = 2;
        int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
        if (d[kz] < 0.0f) std::swap(kx, ky);
        const ShearAxes a = shear_axes(d);
        EXPECT_EQ(a.kz, kz) << x << " " << y << " " << z;
        EXPECT_EQ(a.kx, kx) << x << " " << y << " " << z;
        EXPECT_EQ(a.ky, ky) << x << " " << y << " " << z;
        const ShearAxes ad = shear_axes(Vec3<double>(x, y, z));
        EXPECT_EQ(ad.kz, kz);
        EXPECT_EQ(ad.kx, kx);
        EXPECT_EQ(ad.ky, ky);
        ++checked;
      }
  EXPECT_EQ(checked, 13 * 13 * 13);
}

}  // namespace
}  // namespace wtcheck
