// Bounded exhaustive verification at reduced precision (src/verify/exhaustive.h):
// the P-bit arithmetic really rounds to P bits (with one known Boost deviation,
// characterised below), the reduced grid finds no crack and
// no violation of claims 1-3 at P = 6, 8, 11, and the judge does fail on tests that
// are not watertight or not sign-conservative.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

#include "verify/exhaustive.h"
#include "verify/low_precision.h"

namespace wtcheck {
namespace {

// --- The arithmetic -------------------------------------------------------------

template <unsigned P>
void expect_one_plus_rounding() {
  using R = LowFloat<P>;
  SCOPED_TRACE("P = " + std::to_string(P));
  const R one(1);
  const R half_ulp = ldexp(R(1), -int(P));  // 2^-P, half an ulp of 1
  const R ulp = ldexp(R(1), 1 - int(P));    // 2^(1-P)
  EXPECT_EQ(std::numeric_limits<R>::digits, int(P));
  EXPECT_EQ(std::numeric_limits<R>::epsilon(), ulp);
  EXPECT_NE(one + ulp, one);  // 1 + 2^(1-P) is representable
  // 1 + 2^-P lies halfway between 1 (even) and 1 + 2^(1-P) (odd): ties to even gives 1.
  EXPECT_EQ(one + half_ulp, one);
  // 1 + 3 * 2^-P lies halfway between 1 + 2^(1-P) (odd) and 1 + 2^(2-P) (even).
  EXPECT_EQ(one + R(3) * half_ulp, one + R(2) * ulp);
  // Just above the halfway point rounds up, just below rounds down.
  const R tiny = ldexp(R(1), -int(P) - 3);
  EXPECT_EQ(one + (half_ulp + tiny), one + ulp);
  EXPECT_EQ(one + (half_ulp - tiny), one);
  // A product: (1 + 2^(1-P))^2 = 1 + 2^(2-P) + 2^(2-2P) rounds to 1 + 2^(2-P).
  EXPECT_EQ((one + ulp) * (one + ulp), one + R(2) * ulp);
  // The fallback type holds 1 + 2^-P exactly; converting it back ties to even.
  const LowFallback<P> wide = LowFallback<P>(1) + ldexp(LowFallback<P>(1), -int(P));
  EXPECT_NE(wide, LowFallback<P>(1));
  EXPECT_EQ(R(wide), one);
  // Conversion from float rounds too: 1 + 2^-P as a float becomes 1.
  EXPECT_EQ(R(1.0f + std::ldexp(1.0f, -int(P))), one);
}

TEST(ExhaustiveArithmetic, OnePlusHalfUlpRoundsToNearestEven) {
  expect_one_plus_rounding<6>();
  expect_one_plus_rounding<8>();
  expect_one_plus_rounding<11>();
}

// Round to nearest, ties to even, of a double to P significant bits (reference).
double round_to_bits(double v, int P) {
  if (v == 0) return v;
  int e = 0;
  std::frexp(v, &e);  // v = m 2^e, 0.5 <= |m| < 1
  const double scale = std::ldexp(1.0, P - e);
  return std::nearbyint(v * scale) / scale;  // default rounding mode: to nearest, ties to even
}

// Every product of two P-bit significands, every sum and difference at every relative
// exponent up to P + 2, and every narrowing of an exact product from the fallback type,
// against the reference: Boost rounds like IEEE round-to-nearest-even, with one known
// exception (boostorg/multiprecision#251, present in Debian's Boost 1.74): an effective
// subtraction whose operands' exponents differ by exactly P + 1 is computed as the tie
// a - ulp/2 and rounded to even, so it comes out one ulp too small when a's significand
// is odd (and b is not a power of two). That keeps the subtraction monotone, sign-exact and antisymmetric (checked
// here), which is what the paper's argument needs; exhaustive.cpp counts how often the
// kernel's 2D stage meets it.
template <unsigned P>
void expect_all_products_and_sums_rounded() {
  using R = LowFloat<P>;
  using W = LowFallback<P>;
  SCOPED_TRACE("P = " + std::to_string(P));
  const int n = 1 << (P - 1);
  const double ulp = std::ldexp(1.0, 1 - int(P));  // of x in [1, 2)
  int bad_mul = 0, bad_narrow = 0, bad_wide = 0, bad_add = 0, bad_sub = 0, known_sub = 0, expected_known = 0;
  int not_antisymmetric = 0, not_monotone = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = std::ldexp(double(n + i), 1 - int(P));  // in [1, 2)
      const double y = std::ldexp(double(n + j), 1 - int(P));
      const R rx(x), ry(y);
      if (static_cast<double>(rx * ry) != round_to_bits(x * y, P)) ++bad_mul;
      if (static_cast<double>(W(rx) * W(ry)) != x * y) ++bad_wide;  // exact in 2P + 1 bits
      if (static_cast<double>(R(W(rx) * W(ry))) != round_to_bits(x * y, P)) ++bad_narrow;
      if (P > 8 && j % 16 != 0) continue;
      double previous = -INFINITY;
      for (int k = 0; k <= int(P) + 2; ++k) {  // z shrinks with k: x - z must not decrease
        const double z = std::ldexp(y, -k);
        if (static_cast<double>(rx + R(z)) != round_to_bits(x + z, P)) ++bad_add;
        const double got = static_cast<double>(rx - R(z)), want = round_to_bits(x - z, P);
        // Boost's faulty branch: exponents P + 1 apart, z not a power of two, x odd.
        const bool faulty_branch = k == int(P) + 1 && j != 0 && (n + i) % 2 == 1;
        expected_known += faulty_branch;
        if (got != want) {
          if (faulty_branch && want == x && got == x - ulp)
            ++known_sub;
          else
            ++bad_sub;
        }
        if (static_cast<double>(R(z) - rx) != -got || static_cast<double>(rx + R(-z)) != got) ++not_antisymmetric;
        if (got < previous) ++not_monotone;
        previous = got;
      }
    }
  EXPECT_EQ(bad_mul, 0);
  EXPECT_EQ(bad_wide, 0);
  EXPECT_EQ(bad_narrow, 0);
  EXPECT_EQ(bad_add, 0);
  EXPECT_EQ(bad_sub, 0);
  EXPECT_EQ(not_antisymmetric, 0);
  EXPECT_EQ(not_monotone, 0);
  // Either the known Boost deviation in full, or (a fixed Boost) none at all.
  EXPECT_TRUE(known_sub == 0 || known_sub == expected_known) << known_sub << " of " << expected_known;
  if (known_sub) std::printf("P = %u: Boost misrounds %d subtractions (boostorg/multiprecision#251)\n", P, known_sub);
}

TEST(ExhaustiveArithmetic, ProductsAndSumsRoundToPBits) {
  expect_all_products_and_sums_rounded<6>();
  expect_all_products_and_sums_rounded<8>();
  expect_all_products_and_sums_rounded<11>();
}

TEST(ExhaustiveArithmetic, KernelPicksTheWideFallbackType) {
  // The kernel's own notion of its fallback type, for the instantiated Real.
  static_assert(std::is_same_v<WatertightEdges<LowFloat<6>>::Wide, LowFloat<13>>);
  static_assert(std::is_same_v<WatertightEdges<LowFloat<8>>::Wide, LowFloat<17>>);
  static_assert(std::is_same_v<WatertightEdges<LowFloat<11>>::Wide, LowFloat<23>>);
  using R = LowFloat<6>;
  // Along +z from (0, 0, -1) the shear is the identity: (Bx, By) = (33/32, 1) and
  // (Cx, Cy) = (1, 63/64). Cy Bx = 1 + 2^-6 - 2^-11 rounds to 1 in 6 bits, so the
  // 6-bit U = Cx By - Cy Bx is 0, while the exact U is -(2^-6 - 2^-11).
  const Ray ray{Vec3f(0.0f, 0.0f, -1.0f), Vec3f(0.0f, 0.0f, 1.0f)};
  const Triangle tri{{Vec3f(-1.0f, -1.0f, 0.0f), Vec3f(33.0f / 32, 1.0f, 0.0f), Vec3f(1.0f, 63.0f / 64, 0.0f)}};
  KernelStats stats;
  const auto e = watertight_edges<R, true>(watertight_prepare<R>(ray), tri, stats);
  static_assert(std::is_same_v<std::remove_cvref_t<decltype(e.Uw)>, LowFloat<13>>);
  EXPECT_EQ(e.U0, R(0));
  EXPECT_TRUE(e.fell_back);
  EXPECT_EQ(stats.fallbacks, 1u);
  const double exact_u = -(std::ldexp(1.0, -6) - std::ldexp(1.0, -11));
  EXPECT_EQ(static_cast<double>(e.Uw), exact_u);  // exact in 13 bits
  EXPECT_LT(e.U, R(0));
  // 13 bits hold the product of two 6-bit values exactly.
  EXPECT_EQ(static_cast<double>(LowFloat<13>(R(63.0f / 64)) * LowFloat<13>(R(33.0f / 32))),
            1 + std::ldexp(1.0, -6) - std::ldexp(1.0, -11));
}

// --- The reduced grid: the watertight kernel --------------------------------------

const ExhaustiveResult& reduced_watertight() {
  static const ExhaustiveResult result = [] {
    ExhaustiveOptions o;
    o.grid = ExhaustiveGrid::reduced;
    return run_exhaustive(o);
  }();
  return result;
}

TEST(Exhaustive, ReducedGridIsWatertightAtSixEightAndElevenBits) {
  const ExhaustiveResult& r = reduced_watertight();
  ASSERT_EQ(r.precisions.size(), 3u);
  EXPECT_TRUE(r.ok()) << format_exhaustive_report(r);
  for (const PrecisionResult& p : r.precisions) {
    SCOPED_TRACE("P = " + std::to_string(p.precision));
    EXPECT_EQ(p.fallback_precision, 2 * p.precision + 1);
    // Size of the grid (the reduced grid: 7176 pairs + 3078 fans, 118968 rays).
    EXPECT_GE(p.configurations, 10000u);
    EXPECT_GE(p.shared_edge_configurations, 7000u);
    EXPECT_GE(p.fan_configurations, 3000u);
    EXPECT_GE(p.rays, 110000u);
    EXPECT_GE(p.triangle_tests, 350000u);
    EXPECT_EQ(p.unrepresentable_skipped, 0u);
    // Watertight, in the transformed geometry and on every exactly transformed ray.
    EXPECT_GT(p.expected_hits, 100000u);
    EXPECT_EQ(p.cracks, 0u);
    EXPECT_EQ(p.false_hits_transformed, 0u);
    EXPECT_EQ(p.geometric_misses_exact_transform, 0u);
    EXPECT_GT(p.exact_transform_rays, 0u);
    EXPECT_LT(p.exact_transform_rays, p.rays);  // both kinds of shear are exercised
    EXPECT_GT(p.location[int(PatchLocation::shared_edge)].rays, 10000u);
    EXPECT_GT(p.location[int(PatchLocation::center_vertex)].rays, 1000u);
    EXPECT_EQ(p.location[int(PatchLocation::shared_edge)].misses_exact_transform, 0u);
    EXPECT_EQ(p.location[int(PatchLocation::center_vertex)].misses_exact_transform, 0u);
    EXPECT_EQ(p.location[int(PatchLocation::center_vertex)].misses_rounded_transform, 0u);
    // Claims 1-3, each exercised.
    EXPECT_GT(p.claim1_checked, 500000u);
    EXPECT_EQ(p.claim1_violations, 0u);
    EXPECT_GT(p.claim2_checked, 300000u);
    EXPECT_EQ(p.claim2_violations, 0u);
    EXPECT_GT(p.claim2_both_zero, 0u);
    EXPECT_EQ(p.claim2_final_sign_violations, 0u);
    EXPECT_GT(p.fallbacks, 0u);
    EXPECT_GT(p.claim3_checked, 0u);
    EXPECT_EQ(p.claim3_violations, 0u);
    // The harness's own consistency checks.
    EXPECT_EQ(p.decision_mismatches, 0u);
    EXPECT_EQ(p.classification_mismatches, 0u);
    EXPECT_GT(p.crosscheck_rays, 1000u);
    EXPECT_EQ(p.crosscheck_mismatches, 0u);
    EXPECT_FALSE(p.first_crack.found);
    EXPECT_FALSE(p.first_claim1.found);
  }
  EXPECT_NE(r.grid_description.find("118968"), std::string::npos) << r.grid_description;
}

TEST(Exhaustive, GridDescriptionNamesTheGrid) {
  const std::string d = describe_exhaustive_grid(ExhaustiveGrid::reduced);
  EXPECT_NE(d.find("7176 pairs"), std::string::npos) << d;
  EXPECT_NE(d.find("3078 fans"), std::string::npos) << d;
  EXPECT_NE(d.find("(3,-5,8)"), std::string::npos) << d;
  const std::string f = describe_exhaustive_grid(ExhaustiveGrid::full);
  EXPECT_NE(f.find("75504 pairs"), std::string::npos) << f;
  EXPECT_NE(f.find("35154 fans"), std::string::npos) << f;
  EXPECT_NE(f.find("2381688"), std::string::npos) << f;
}

TEST(Exhaustive, RejectsUnsupportedPrecisions) {
  ExhaustiveOptions o;
  o.grid = ExhaustiveGrid::reduced;
  o.precisions = {7};
  EXPECT_THROW(run_exhaustive(o), std::invalid_argument);
}

// --- The judge can fail ------------------------------------------------------------

ExhaustiveResult run_control(ExhaustiveVariant v, std::vector<int> precisions) {
  ExhaustiveOptions o;
  o.grid = ExhaustiveGrid::reduced;
  o.variant = v;
  o.precisions = std::move(precisions);
  return run_exhaustive(o);
}

// --- Exactly one hit -------------------------------------------------------------------

TEST(ExhaustiveSingleHit, SingleKernelReportsEverySharedEdgeAndCentreOnce) {
  const ExhaustiveResult r = run_control(ExhaustiveVariant::watertight_single, {6, 8, 11});
  for (const PrecisionResult& p : r.precisions) {
    SCOPED_TRACE("P = " + std::to_string(p.precision));
    EXPECT_TRUE(p.single_hit_claimed);
    EXPECT_GT(p.single_hit_checked, 1000u);
    EXPECT_EQ(p.single_hit_violations, 0u) << p.first_single_hit_violation.detail;
    // Still watertight, its 2D stage unchanged, and every hit the displaced-ray rule's.
    EXPECT_EQ(p.cracks, 0u);
    EXPECT_EQ(p.geometric_misses_exact_transform, 0u);
    EXPECT_EQ(p.decision_mismatches, 0u) << p.first_decision_mismatch.detail;
    EXPECT_TRUE(p.ok());
  }
  EXPECT_TRUE(r.ok());
}

// The negative control: the paper's kernel counts a zero as inside for both neighbours.
TEST(ExhaustiveSingleHit, PapersKernelReportsSharedEdgesTwice) {
  const ExhaustiveResult r = run_control(ExhaustiveVariant::watertight, {6, 8, 11});
  for (const PrecisionResult& p : r.precisions) {
    SCOPED_TRACE("P = " + std::to_string(p.precision));
    EXPECT_FALSE(p.single_hit_claimed);
    EXPECT_GT(p.single_hit_violations, 0u);
    ASSERT_TRUE(p.first_single_hit_violation.found);
    EXPECT_TRUE(p.ok());  // it does not claim a single hit
  }
}

TEST(ExhaustiveControls, ZeroCountedAsOutsideCracks) {
  const ExhaustiveResult r = run_control(ExhaustiveVariant::strict_edges, {6});
  const PrecisionResult& p = r.precisions.at(0);
  EXPECT_FALSE(r.ok());
  EXPECT_GT(p.cracks, 10000u);
  EXPECT_GT(p.geometric_misses_exact_transform, 10000u);
  EXPECT_GT(p.location[int(PatchLocation::shared_edge)].misses_exact_transform, 0u);
  EXPECT_GT(p.location[int(PatchLocation::center_vertex)].misses_exact_transform, 0u);
  ASSERT_TRUE(p.first_crack.found);
  EXPECT_FALSE(p.first_crack.example.triangles.empty());
  EXPECT_NE(p.first_crack.detail.find("crack"), std::string::npos);
  // The arithmetic is the kernel's: the claims still hold.
  EXPECT_EQ(p.claim1_violations + p.claim2_violations + p.claim3_violations, 0u);
}

TEST(ExhaustiveControls, FusedEdgeFunctionsAreNotSignConservative) {
  const ExhaustiveResult r = run_control(ExhaustiveVariant::fma_edges, {6, 11});
  for (const PrecisionResult& p : r.precisions) {
    SCOPED_TRACE("P = " + std::to_string(p.precision));
    EXPECT_GT(p.claim1_violations, 0u);
    EXPECT_GT(p.claim2_violations, 0u);
    EXPECT_TRUE(p.first_claim1.found);
    EXPECT_TRUE(p.first_claim2.found);
  }
}

TEST(ExhaustiveControls, NarrowFallbackIsNotExact) {
  const ExhaustiveResult r = run_control(ExhaustiveVariant::narrow_fallback, {6});
  const PrecisionResult& p = r.precisions.at(0);
  EXPECT_EQ(p.fallback_precision, 7);
  EXPECT_GT(p.claim3_violations, 0u);
  EXPECT_TRUE(p.first_claim3.found);
  EXPECT_EQ(p.claim1_violations + p.claim2_violations, 0u);
}

TEST(ExhaustiveControls, MollerTrumboreInSixBitsMissesThePatch) {
  const ExhaustiveResult r = run_control(ExhaustiveVariant::moller_trumbore, {6});
  const PrecisionResult& p = r.precisions.at(0);
  EXPECT_GT(p.geometric_misses_exact_transform + p.geometric_misses_rounded_transform, 0u);
  EXPECT_TRUE(p.first_geometric_miss_exact.found || p.first_geometric_miss_rounded.found);
}

TEST(ExhaustiveControls, WithoutTheFallbackStillWatertightButNotExact) {
  // Section 3.2: treating a zero edge value as inside keeps the test watertight
  // without the fallback, at the price of hits outside the triangle.
  const ExhaustiveResult r = run_control(ExhaustiveVariant::watertight_no_fallback, {6, 8});
  std::uint64_t outside = 0;
  for (const PrecisionResult& p : r.precisions) {
    SCOPED_TRACE("P = " + std::to_string(p.precision));
    EXPECT_EQ(p.fallback_precision, 0);
    EXPECT_EQ(p.cracks, 0u);
    EXPECT_EQ(p.geometric_misses_exact_transform, 0u);
    EXPECT_EQ(p.claim1_violations + p.claim2_violations, 0u);
    EXPECT_EQ(p.fallbacks, 0u);
    outside += p.false_hits_transformed;
  }
  EXPECT_GT(outside, 0u);
}

}  // namespace
}  // namespace wtcheck
