// The CGAL oracle on hand-made exact cases of every category, both windings,
// subnormal and huge coordinates, and the soundness of its tolerance band.
#include <gtest/gtest.h>

#include <cmath>

#include "adversarial_cases.h"
#include "boost_oracle.h"
#include "oracle/oracle.h"

namespace wtcheck {
namespace {

using oracle::Category;

const Triangle kTri{{Vec3f(0, 0, 0), Vec3f(1, 0, 0), Vec3f(0, 1, 0)}};

Triangle reversed(const Triangle& t) { return Triangle{{t[0], t[2], t[1]}}; }

Triangle scaled(const Triangle& t, float s) { return Triangle{{s * t[0], s * t[1], s * t[2]}}; }

Ray ray(Vec3f o, Vec3f d, float tnear = 0.0f, float tfar = INFINITY) { return Ray{o, d, tnear, tfar}; }

// Scaling by a power of two is exact unless a coordinate under- or overflows.
bool scales_exactly(const Vec3f& v, float s) {
  for (int k = 0; k < 3; ++k)
    if ((s * v[k]) / s != v[k]) return false;
  return true;
}
bool scales_exactly(const Ray& r, const Triangle& t, float s) {
  return scales_exactly(r.org, s) && scales_exactly(t[0], s) && scales_exactly(t[1], s) &&
         scales_exactly(t[2], s);
}

oracle::PairResult classify(const Ray& r, const Triangle& t) {
  oracle::Stats s;
  return oracle::classify(r, t, s);
}

struct HandCase {
  const char* name;
  Ray r;
  Triangle t;
  Category expected;
};

std::vector<HandCase> hand_cases() {
  const Vec3f up(0, 0, 1);
  return {
      {"interior", ray({0.25f, 0.25f, -1}, up), kTri, Category::interior},
      {"edge", ray({0.5f, 0, -1}, up), kTri, Category::edge},
      {"hypotenuse", ray({0.5f, 0.5f, -1}, up), kTri, Category::edge},
      {"vertex", ray({0, 0, -1}, up), kTri, Category::vertex},
      {"vertex_b", ray({1, 0, -1}, up), kTri, Category::vertex},
      {"outside", ray({2, 2, -1}, up), kTri, Category::outside},
      {"just_outside", ray({0.5f, std::nextafter(0.0f, -1.0f), -1}, up), kTri, Category::outside},
      {"just_inside", ray({0.5f, std::nextafter(0.0f, 1.0f), -1}, up), kTri, Category::interior},
      {"parallel", ray({0.25f, 0.25f, -1}, {1, 0, 0}), kTri, Category::parallel},
      {"coplanar", ray({-1, 0.25f, 0}, {1, 0, 0}), kTri, Category::parallel},
      {"collinear", ray({0, 0, -1}, up), Triangle{{Vec3f(0, 0, 0), Vec3f(1, 1, 0), Vec3f(2, 2, 0)}},
       Category::degenerate},
      {"coincident", ray({0, 0, -1}, up), Triangle{{Vec3f(1, 1, 1), Vec3f(1, 1, 1), Vec3f(1, 1, 1)}},
       Category::degenerate},
      {"two_equal", ray({0, 0, -1}, up), Triangle{{Vec3f(0, 0, 0), Vec3f(0, 0, 0), Vec3f(0, 1, 0)}},
       Category::degenerate},
      {"behind", ray({0.25f, 0.25f, 1}, up), kTri, Category::out_of_range},
      {"beyond_tfar", ray({0.25f, 0.25f, -1}, up, 0.0f, 0.5f), kTri, Category::out_of_range},
      {"at_tfar", ray({0.25f, 0.25f, -1}, up, 0.0f, 1.0f), kTri, Category::out_of_range},
      {"at_tnear", ray({0.25f, 0.25f, -1}, up, 1.0f, 2.0f), kTri, Category::out_of_range},
      {"inside_range", ray({0.25f, 0.25f, -1}, up, 0.5f, 1.5f), kTri, Category::interior},
      {"origin_on_triangle", ray({0.25f, 0.25f, 0}, up), kTri, Category::out_of_range},
      // Precedence: a parallel ray whose line also misses is `parallel`; a line that
      // misses behind the origin is `outside`.
      {"parallel_outside", ray({5, 5, -1}, {1, 0, 0}), kTri, Category::parallel},
      {"outside_behind", ray({2, 2, 1}, up), kTri, Category::outside},
      {"degenerate_parallel", ray({0, 0, -1}, {1, 1, 0}),
       Triangle{{Vec3f(0, 0, 0), Vec3f(1, 1, 0), Vec3f(2, 2, 0)}}, Category::degenerate},
  };
}

TEST(Oracle, HandMadeCasesEveryCategoryBothWindings) {
  for (const HandCase& h : hand_cases()) {
    const auto a = classify(h.r, h.t);
    const auto b = classify(h.r, reversed(h.t));
    EXPECT_EQ(a.category, h.expected) << h.name;
    EXPECT_EQ(b.category, h.expected) << h.name << " reversed";
    EXPECT_EQ(a.facing, -b.facing) << h.name;
  }
}

TEST(Oracle, FacingFollowsWinding) {
  // kTri is counter-clockwise seen from +z: a ray going down (-z) meets its front face.
  EXPECT_EQ(classify(ray({0.25f, 0.25f, 1}, {0, 0, -1}), kTri).facing, 1);
  EXPECT_EQ(classify(ray({0.25f, 0.25f, -1}, {0, 0, 1}), kTri).facing, -1);
}

TEST(Oracle, ExactTRoundedToNearestFloat) {
  const auto r = classify(ray({0.25f, 0.25f, -3}, {0, 0, 3}), kTri);
  ASSERT_EQ(r.category, Category::interior);
  EXPECT_EQ(r.t, 1.0f);
  // t = 1/3 is not a float: the nearest one.
  const auto third = classify(ray({0.25f, 0.25f, -1}, {0, 0, 3}), kTri);
  EXPECT_EQ(third.t, 1.0f / 3.0f);
  EXPECT_EQ(oracle::exact_plane_t(ray({0.25f, 0.25f, -1}, {0, 0, 3}), kTri), "1/3");
  EXPECT_FALSE(oracle::exact_plane_t(ray({0.25f, 0.25f, -1}, {1, 0, 0}), kTri).has_value());
}

TEST(Oracle, SubnormalCoordinatesKeepCategories) {
  for (float s : {0x1p-140f, 0x1p-146f}) {
    for (const HandCase& h : hand_cases()) {
      if (h.r.tnear != 0.0f || std::isfinite(h.r.tfar)) continue;  // t is scale-free only without bounds
      if (!scales_exactly(h.r, h.t, s)) continue;
      const Ray r = ray(s * h.r.org, h.r.dir);
      EXPECT_EQ(classify(r, scaled(h.t, s)).category, h.expected) << h.name << " at scale " << s;
    }
  }
  // Fully subnormal: vertices on the grid 2^-149 Z, hit at t = 4 * 2^-149.
  const float u = 0x1p-149f;
  const Triangle t{{Vec3f(0, 0, 0), Vec3f(8 * u, 0, 0), Vec3f(0, 8 * u, 0)}};
  const auto r = classify(ray({u, u, -4 * u}, {0, 0, 1}), t);
  EXPECT_EQ(r.category, Category::interior);
  EXPECT_EQ(r.t, 4 * u);
  EXPECT_EQ(classify(ray({4 * u, 4 * u, -4 * u}, {0, 0, 1}), t).category, Category::edge);
  EXPECT_EQ(classify(ray({5 * u, 4 * u, -4 * u}, {0, 0, 1}), t).category, Category::outside);
}

TEST(Oracle, HugeCoordinatesAndExponentGaps) {
  for (float s : {0x1p100f, 0x1p120f}) {
    for (const HandCase& h : hand_cases()) {
      if (h.r.tnear != 0.0f || std::isfinite(h.r.tfar)) continue;
      if (!scales_exactly(h.r, h.t, s)) continue;
      EXPECT_EQ(classify(ray(s * h.r.org, h.r.dir), scaled(h.t, s)).category, h.expected) << h.name;
    }
  }
  // A triangle at 1e30 next to an origin at 1e-30: differences are not exact in double.
  const Triangle far{{Vec3f(1e30f, 0, 0), Vec3f(1e30f, 1e30f, 0), Vec3f(1e30f, 0, 1e30f)}};
  oracle::Stats st;
  const Ray r = ray({1e-30f, 1e-30f, 1e-30f}, {1, 1e-30f, 1e-30f});
  const auto res = oracle::classify(r, far, st);
  EXPECT_EQ(st.exact_path, 1u);
  const auto b = crosscheck::classify(r, far);
  EXPECT_EQ(std::string(oracle::to_string(res.category)), b.category);
  EXPECT_EQ(res.category, Category::interior);
}

TEST(Oracle, BandOnHandCases) {
  const Vec3f up(0, 0, 1);
  EXPECT_FALSE(classify(ray({0.25f, 0.25f, -1}, up), kTri).in_band);
  EXPECT_FALSE(classify(ray({2, 2, -1}, up), kTri).in_band);
  EXPECT_TRUE(classify(ray({0.5f, 0, -1}, up), kTri).in_band);
  EXPECT_TRUE(classify(ray({0, 0, -1}, up), kTri).in_band);
  EXPECT_TRUE(classify(ray({0.5f, std::nextafter(0.0f, 1.0f), -1}, up), kTri).in_band);
  // Back faces are robust misses for a culling kernel, hits for a two-sided one.
  const auto back = classify(ray({0.25f, 0.25f, -1}, up), kTri);
  EXPECT_EQ(back.facing, -1);
  EXPECT_FALSE(back.in_band_cull);
  // The depth test at the origin plane is in band.
  EXPECT_TRUE(classify(ray({0.25f, 0.25f, 0}, up), kTri).in_band);
}

// Robust signs never contradict exact signs; a robust decision equals the exact one.
TEST(Oracle, BandIsConsistentWithExactDecision) {
  oracle::Stats st;
  for (std::uint64_t i = 0; i < 200000; ++i) {
    const Case c = testing::adversarial_case(11, i);
    for (const Triangle& t : c.triangles) {
      const auto r = oracle::classify(c.ray, t, st);
      for (int k = 0; k < 3; ++k) {
        if (r.edge_robust[k] != oracle::RobustSign::undecided) {
          ASSERT_EQ(to_int(r.edge_robust[k]), r.edge_sign[k]) << "case " << i;
        }
      }
      const bool robust_hit = !r.in_band && oracle::is_hit(r.category);
      if (r.category == Category::edge || r.category == Category::vertex) {
        ASSERT_TRUE(r.in_band);
      }
      if (robust_hit) {
        ASSERT_EQ(r.category, Category::interior) << "case " << i;
      }
      if (!r.in_band_cull && oracle::is_hit(r.category) && r.facing > 0) {
        ASSERT_EQ(r.category, Category::interior);
      }
    }
  }
}

// The band encloses Section 3.3's perturbation: moving every sheared vertex
// coordinate anywhere inside 0.999 of the bound (box corners included) never flips
// the exact decision of a pair that the oracle says is outside the band.
TEST(Oracle, BandEnclosesSection33Perturbations) {
  using crosscheck::Rational;
  oracle::Stats st;
  std::uint64_t flips = 0, checked = 0, tiny_far_robust_misses = 0;
  for (std::uint64_t i = 0; i < 60000; ++i) {
    Case c = all_generators()[i % 2].make(3, i);
    if (i % 3 == 2) {
      // A tiny triangle missed far away (Section 3.2), where the band is wider than
      // the triangle: only the hull-of-boxes test can call such a miss robust.
      Rng g(i);
      const Vec3f ctr(1e4f, float(g.uniform(0.01, 100)), float(g.uniform(0.01, 100)));
      const double size = std::pow(10.0, g.uniform(-6, -1));
      for (int v = 0; v < 3; ++v)
        c.triangles[0][v] = ctr + Vec3f(float(g.uniform(-size, size)), float(g.uniform(-size, size)),
                                        float(g.uniform(-size, size)));
      c.triangles.resize(1);
      c.ray = Ray{Vec3f(0, 0, 0), Vec3f(1, float(g.uniform(-1e-2, 1e-2)), float(g.uniform(-1e-2, 1e-2))),
                  0.0f, INFINITY};
    }
    const Vec3f& o = c.ray.org;
    const Vec3f& d = c.ray.dir;
    int kz = 0;
    if (std::fabs(d[1]) > std::fabs(d[kz])) kz = 1;
    if (std::fabs(d[2]) > std::fabs(d[kz])) kz = 2;
    int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
    if (d[kz] < 0) std::swap(kx, ky);
    const Rational Sx = Rational(double(d[kx])) / Rational(double(d[kz]));
    const Rational Sy = Rational(double(d[ky])) / Rational(double(d[kz]));
    Rng rng(i);
    for (const Triangle& t : c.triangles) {
      const auto r = oracle::classify(c.ray, t, st);
      if (r.in_band) continue;
      ++checked;
      const bool hit = oracle::is_hit(r.category);
      tiny_far_robust_misses += (i % 3 == 2) && !hit;
      for (int trial = 0; trial < 16; ++trial) {
        Rational x[3], y[3];
        for (int v = 0; v < 3; ++v) {
          const double X = double(t[v][kx]) - double(o[kx]);
          const double Y = double(t[v][ky]) - double(o[ky]);
          const double Z = double(t[v][kz]) - double(o[kz]);
          const double dx = 0.999 * 0x1p-24 * 5 * (std::fabs(X) + std::fabs(Z));
          const double dy = 0.999 * 0x1p-24 * 5 * (std::fabs(Y) + std::fabs(Z));
          // Corners of the boxes, points pulled towards the ray, and uniform points.
          const double X0 = X - (double(d[kx]) / double(d[kz])) * Z;
          const double Y0 = Y - (double(d[ky]) / double(d[kz])) * Z;
          const double ux = trial < 4 ? (rng.coin() ? 1 : -1) : trial < 8 ? (X0 > 0 ? -1 : 1) : rng.uniform(-1, 1);
          const double uy = trial < 4 ? (rng.coin() ? 1 : -1) : trial < 8 ? (Y0 > 0 ? -1 : 1) : rng.uniform(-1, 1);
          x[v] = Rational(X) - Sx * Rational(Z) + Rational(ux * dx);
          y[v] = Rational(Y) - Sy * Rational(Z) + Rational(uy * dy);
        }
        const Rational e[3] = {x[2] * y[1] - y[2] * x[1], x[0] * y[2] - y[0] * x[2],
                               x[1] * y[0] - y[1] * x[0]};
        const bool neg = e[0] < 0 || e[1] < 0 || e[2] < 0, pos = e[0] > 0 || e[1] > 0 || e[2] > 0;
        const bool line_hit = !(neg && pos) && (pos || neg);
        // Only the line decision is perturbed here; the range is t > 0 on both sides.
        if (r.category == Category::out_of_range) continue;
        if (line_hit != hit) ++flips;
      }
    }
  }
  EXPECT_GT(checked, 10000u);
  EXPECT_GT(tiny_far_robust_misses, 1000u);
  EXPECT_EQ(flips, 0u);
}

}  // namespace
}  // namespace wtcheck
