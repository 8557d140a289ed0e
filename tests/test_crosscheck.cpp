// The CGAL oracle against the independent Boost.Multiprecision classifier on a
// million adversarial cases: they must agree on every pair.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdlib>

#include "adversarial_cases.h"
#include "generators/generator.h"
#include "judge/judge.h"
#include "boost_oracle.h"
#include "io/case_io.h"
#include "oracle/frame.h"
#include "oracle/oracle.h"

namespace wtcheck {
namespace {

std::uint64_t crosscheck_cases() {
  if (const char* env = std::getenv("WTCHECK_CROSSCHECK_CASES")) return std::strtoull(env, nullptr, 10);
  return 1'000'000;
}

// Whether the oracle's result on a pair agrees with the Boost classifier's: the category,
// the facing, the edge signs where the line meets the plane, and the float t of a hit.
bool agrees(const oracle::PairResult& r, const crosscheck::BoostVerdict& b) {
  bool agree = oracle::to_string(r.category) == b.category;
  if (b.category != "degenerate") {
    agree = agree && r.facing == -b.det_sign;
    if (b.has_t)
      for (int k = 0; k < 3; ++k) agree = agree && r.edge_sign[k] == b.bary_sign[k] * r.facing;
  }
  if (oracle::is_hit(r.category))
    agree = agree && std::bit_cast<std::uint32_t>(r.t) == std::bit_cast<std::uint32_t>(crosscheck::to_float_nearest(b.t));
  return agree;
}

TEST(CrossCheck, CgalOracleAgreesWithBoostRationalsOnAdversarialCases) {
  const std::uint64_t n = crosscheck_cases();
  oracle::Stats stats;
  std::array<std::uint64_t, oracle::kCategoryCount> seen{};
  std::uint64_t pairs = 0, disagreements = 0, exact_t_compared = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    const Case c = testing::adversarial_case(7, i);
    for (const Triangle& tri : c.triangles) {
      ++pairs;
      const oracle::PairResult r = oracle::classify(c.ray, tri, stats);
      const crosscheck::BoostVerdict b = crosscheck::classify(c.ray, tri);
      ++seen[int(r.category)];
      bool agree = agrees(r, b);
      if (i % 16 == 0 && b.has_t) {
        ++exact_t_compared;
        const auto t = oracle::exact_plane_t(c.ray, tri);
        agree = agree && t && *t == b.t.str();
      }
      if (!agree) {
        ++disagreements;
        if (disagreements <= 5)
          ADD_FAILURE() << "case " << i << ": CGAL says " << oracle::to_string(r.category)
                        << ", Boost says " << b.category << "\n"
                        << case_to_json(c).dump();
      }
    }
  }
  EXPECT_EQ(disagreements, 0u) << "of " << pairs << " pairs";
  // The mix must really exercise every category and the exact-rational path.
  for (int k = 0; k < oracle::kCategoryCount; ++k)
    EXPECT_GT(seen[k], 0u) << "no " << oracle::to_string(oracle::Category(k)) << " pair";
  EXPECT_GT(stats.exact_path, 0u);
  EXPECT_GT(exact_t_compared, 0u);
  std::printf("pairs %llu, exact path %llu, exact t %llu, categories:", (unsigned long long)pairs,
              (unsigned long long)stats.exact_path, (unsigned long long)stats.exact_t);
  for (int k = 0; k < oracle::kCategoryCount; ++k)
    std::printf(" %s=%llu", std::string(oracle::to_string(oracle::Category(k))).c_str(),
                (unsigned long long)seen[k]);
  std::printf("\n");
}

// The oracle's double enclosure of t holds the exact t (Boost rationals) on every hit of
// the adversarial cases whose differences are exact, and is not loose to the point of
// proving nothing: a sixteenth of it misses the exact t on some of them.
TEST(CrossCheck, DoubleEnclosureOfTHoldsTheExactT) {
  const std::uint64_t n = crosscheck_cases() / 10;
  std::uint64_t bounded = 0, held = 0, sixteenth_missed = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    const Case c = testing::adversarial_case(11, i);
    for (const Triangle& tri : c.triangles) {
      const crosscheck::BoostVerdict b = crosscheck::classify(c.ray, tri);
      if (!b.has_t) continue;
      bool exact = true;
      for (int k = 0; k < 3; ++k) {
        double d;
        exact &= oracle::exact_difference(tri[0][k], c.ray.org[k], d);
        exact &= oracle::exact_difference(tri[1][k], tri[0][k], d);
        exact &= oracle::exact_difference(tri[2][k], tri[0][k], d);
      }
      if (!exact) continue;
      const auto [lo, hi] = oracle::t_enclosure(c.ray, tri);
      if (lo == -1.0 && hi == 1.0) continue;
      ++bounded;
      held += crosscheck::Rational(lo) <= b.t && b.t <= crosscheck::Rational(hi);
      const double mid = lo / 2 + hi / 2, quarter = (hi / 2 - lo / 2) / 16;
      sixteenth_missed += !(crosscheck::Rational(mid - quarter) <= b.t && b.t <= crosscheck::Rational(mid + quarter));
    }
  }
  EXPECT_GT(bounded, n / 2);
  EXPECT_EQ(held, bounded);
  EXPECT_GT(sixteenth_missed, 0u);
  std::printf("t enclosures %llu, a sixteenth of them missed %llu\n", (unsigned long long)bounded,
              (unsigned long long)sixteenth_missed);
}

// The enclosure of t at a vertex the ray goes through holds the exact t on every vertex
// hit of the adversarial cases whose differences are exact; the vertex is the one whose
// barycentric coordinate is not 0.
TEST(CrossCheck, VertexEnclosureOfTHoldsTheExactT) {
  const std::uint64_t n = crosscheck_cases() / 10;
  std::uint64_t vertex_hits = 0, held = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    const Case c = testing::adversarial_case(13, i);
    for (const Triangle& tri : c.triangles) {
      const crosscheck::BoostVerdict b = crosscheck::classify(c.ray, tri);
      if (b.category != "vertex") continue;
      const int v = b.bary_sign[0] != 0 ? 0 : b.bary_sign[1] != 0 ? 1 : 2;
      bool exact = true;
      for (int k = 0; k < 3; ++k) {
        double d;
        exact &= oracle::exact_difference(tri[v][k], c.ray.org[k], d);
      }
      if (!exact) continue;
      ++vertex_hits;
      const auto [lo, hi] = oracle::vertex_t_enclosure(c.ray, tri, v);
      held += crosscheck::Rational(lo) <= b.t && b.t <= crosscheck::Rational(hi);
    }
  }
  EXPECT_GT(vertex_hits, n / 20);
  EXPECT_EQ(held, vertex_hits);
  // The adversarial rays aimed at a vertex mostly have a t the double quotient gives
  // exactly; these have t = m / j, which it rounds: the ray (j, 2j, 3j) from the origin
  // through the vertex m (1, 2, 3).
  std::uint64_t rounded = 0, rounded_held = 0;
  for (int j : {3, 7, 11, 13, 49})
    for (int m = 1; m <= 60; ++m) {
      const float fm = float(m);
      const Ray ray{Vec3f(0, 0, 0), Vec3f(float(j), float(2 * j), float(3 * j)), 0.0f, INFINITY};
      const Vec3f p(fm, 2 * fm, 3 * fm);
      const Triangle tri{{p, Vec3f(fm + 1, 2 * fm, 3 * fm), Vec3f(fm, 2 * fm + 1, 3 * fm)}};
      const crosscheck::BoostVerdict b = crosscheck::classify(ray, tri);
      ASSERT_EQ(b.category, "vertex") << "m " << m << " j " << j;
      const auto [lo, hi] = oracle::vertex_t_enclosure(ray, tri, 0);
      rounded += m % j != 0;
      rounded_held += (m % j != 0) & (crosscheck::Rational(lo) <= b.t) & (b.t <= crosscheck::Rational(hi));
    }
  EXPECT_GT(rounded, 250u);
  EXPECT_EQ(rounded_held, rounded);
  std::printf("vertex t enclosures %llu, and %llu of a rounded t\n", (unsigned long long)vertex_hits,
              (unsigned long long)rounded);
}

// The judge's path (CaseFacts: vertex frames shared through the patch topology, and the
// screen over larger patches) against the Boost classifier on every generator's cases,
// closed meshes and fans included: they must agree on every pair. Pairs of the shape the
// screen decides (robust misses in patches it runs over) must be a large share of them;
// that the screen itself decides them is OracleFrames.TheScreenDecidesMostPairsOfAMeshAsTheGeneralPath.
TEST(CrossCheck, JudgePathAgreesWithBoostRationalsOnEveryGenerator) {
  std::uint64_t pairs = 0, disagreements = 0, screened_shape = 0;
  for (const GeneratorInfo& g : all_generators()) {
    const std::uint64_t cases = g.name == "closed_small" ? 400 : 4000;
    for (std::uint64_t i = 0; i < cases; ++i) {
      const Case c = g.make(17, i);
      CaseFacts facts;
      oracle::Stats stats;
      facts.establish(c, stats);
      for (std::size_t t = 0; t < c.triangles.size(); ++t) {
        ++pairs;
        const oracle::PairResult& r = facts.oracle()[t];
        screened_shape += c.triangles.size() >= 8 && r.category == oracle::Category::outside && r.facing_robust;
        if (agrees(r, crosscheck::classify(c.ray, c.triangles[t]))) continue;
        if (++disagreements <= 5)
          ADD_FAILURE() << g.name << " case " << i << " triangle " << t << ": CGAL says "
                        << oracle::to_string(r.category) << "\n" << case_to_json(c).dump();
      }
    }
  }
  EXPECT_EQ(disagreements, 0u) << "of " << pairs << " pairs";
  EXPECT_GT(screened_shape, pairs / 4);
}

}  // namespace
}  // namespace wtcheck
